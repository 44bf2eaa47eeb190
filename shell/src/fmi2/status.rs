//! FMI 2.0's status queries (`fmi2GetXStatus`), which FMI 3.0 does not have.

use crate::call::Call;
use crate::error::{CallError, Fail};
use crate::instance::{Instance, Outcome};
use crate::model::Model;
use crate::status::Status;

impl<M: Model> Instance<M> {
    /// A status the FMU answers (FMI 2.0's `fmi2GetXStatus`): `value` for the one `kind` it
    /// knows, Discard for the rest.
    pub fn status_kind<T>(
        &self,
        call: Call,
        kind: i32,
        known: (i32, &str),
        value: T,
    ) -> Result<T, Fail<M::Error>> {
        self.require(call)?;
        if kind == known.0 {
            Ok(value)
        } else {
            Err(CallError::Refused {
                status: Status::Discard,
                reason: format!(
                    "status kind {kind} is not available; only {} ({})",
                    known.1, known.0
                ),
            }
            .into())
        }
    }

    pub fn status_other(&self, call: Call, kind: i32) -> Outcome<M> {
        self.require(call)?;
        Err(CallError::Refused {
            status: Status::Discard,
            reason: format!("status kind {kind} is not available (the FMU runs synchronously)"),
        }
        .into())
    }
}
