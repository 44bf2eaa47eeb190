//! The rules importers apply to `modelDescription.xml` (FMI 2.0.5 section 2.2, as fmpy's
//! `validation.py` and fmusim check them), applied to the variable table and the structure
//! generated from it. Every problem is returned, each naming the variable it concerns.

use crate::model_description::structure;
use crate::units;
use fmi_shell::variable::{Causality, Initial, VarType, Variability, Variable};

/// Whether (causality, variability, initial) is a legal combination, by the table of 2.2.7.
fn combination_ok(c: Causality, v: Variability, i: Initial) -> bool {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    match (c, v) {
        (C::Parameter, V::Fixed) => i == I::Exact,
        (C::Parameter, _) => false,
        (C::Input, V::Discrete | V::Continuous) => i == I::Unset,
        (C::Input, _) => false,
        (C::Output, V::Discrete | V::Continuous) => matches!(i, I::Exact | I::Calculated),
        (C::Output, V::Fixed) => false,
        (C::Local, V::Fixed) => i == I::Calculated,
        (C::Local, V::Discrete | V::Continuous) => matches!(i, I::Exact | I::Calculated),
    }
}

/// `name` of the structured naming convention without quotes: dotted `B-name`s, each with
/// optional array subscripts (`element[1].p2`, `a[1,2]`; FMI 2.0, 2.2.9), or `der(` one `)`
/// for a state derivative.
fn structured_name_ok(name: &str) -> bool {
    if let Some(inner) = name.strip_prefix("der(").and_then(|n| n.strip_suffix(')')) {
        return structured_name_ok(inner);
    }
    name.split('.').all(|part| {
        let (base, subscripts) = match part.split_once('[') {
            Some((base, rest)) => (base, Some(rest)),
            None => (part, None),
        };
        let mut chars = base.chars();
        let base_ok = matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
            && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
        let subscripts_ok = subscripts.is_none_or(|rest| {
            rest.strip_suffix(']').is_some_and(|inner| {
                inner
                    .split(',')
                    .all(|n| !n.is_empty() && n.chars().all(|c| c.is_ascii_digit()))
            })
        });
        base_ok && subscripts_ok
    })
}

/// Every problem found, as "variable (index n): problem".
pub fn validate<B>(vars: &[Variable<B>]) -> Vec<String> {
    let mut problems = Vec::new();
    if vars.is_empty() {
        problems.push("ModelVariables must hold at least one variable".into());
    }
    for (i, v) in vars.iter().enumerate() {
        let at = format!("variable \"{}\" (index {})", v.name, i + 1);
        let mut bad = |msg: String| problems.push(format!("{at}: {msg}"));
        row_problems(vars, i, v, &mut bad);
        type_problems(vars, v, &mut bad);
    }
    problems.extend(structure_problems(vars));
    problems
}

/// What fmpy and fmusim check of one row: its name, description, value reference, the
/// causality, variability and initial together, its start value and its bounds.
fn row_problems<B>(vars: &[Variable<B>], i: usize, v: &Variable<B>, bad: &mut impl FnMut(String)) {
    if !structured_name_ok(v.name) {
        bad("name does not follow variableNamingConvention=\"structured\"".into());
    }
    if v.description.trim().is_empty() {
        bad("has no description".into());
    }
    for (j, w) in vars.iter().enumerate().skip(i + 1) {
        if w.name == v.name {
            bad(format!("name repeated at index {}", j + 1));
        }
        // FMI 3.0 wants every value reference unique, whatever the type (FMI 2.0 only
        // within one type's functions): both descriptions come from this table.
        if w.vr == v.vr {
            bad(format!(
                "valueReference {} shared with \"{}\" ({:?}; FMI 3.0 needs it unique)",
                v.vr, w.name, w.ty
            ));
        }
    }
    if !combination_ok(v.causality, v.variability, v.initial) {
        bad(format!(
            "causality {:?}, variability {:?}, initial {:?} is not a legal combination",
            v.causality, v.variability, v.initial
        ));
    }
    let needs_start = v.causality == Causality::Input || v.initial == Initial::Exact;
    if needs_start && v.start.is_none() {
        bad("needs a start value".into());
    }
    if v.initial == Initial::Calculated && v.start.is_some() {
        bad("initial=\"calculated\" must not have a start value".into());
    }
    if let Some(s) = v.start {
        if !s.is_finite() {
            bad(format!("start value {s} is not finite"));
        }
    }
    // fmpy's rules: min <= max, and a start value within them.
    if let (Some(lo), Some(hi)) = (v.min, v.max) {
        if lo > hi {
            bad(format!("min {lo} is greater than max {hi}"));
        }
    }
    if let (Some(s), Some(lo)) = (v.start, v.min) {
        if s < lo {
            bad(format!("start value {s} is below min {lo}"));
        }
    }
    if let (Some(s), Some(hi)) = (v.start, v.max) {
        if s > hi {
            bad(format!("start value {s} is above max {hi}"));
        }
    }
    if let Some(n) = v.nominal {
        if !(n.is_finite() && n > 0.0) {
            bad(format!("nominal {n} must be finite and positive"));
        }
    }
}

/// The rules of a row's type: no continuous or dimensioned whole numbers, an Enumeration
/// with its declared type and a start among its items.
fn type_problems<B>(vars: &[Variable<B>], v: &Variable<B>, bad: &mut impl FnMut(String)) {
    if v.ty != VarType::Real && v.variability == Variability::Continuous {
        bad(format!("an {:?} cannot be continuous", v.ty));
    }
    if v.ty != VarType::Real && (!v.unit.is_empty() || v.nominal.is_some()) {
        bad(format!("an {:?} has no unit or nominal", v.ty));
    }
    if let Some(s) = v
        .start
        .filter(|s| v.ty != VarType::Real && s.fract() != 0.0)
    {
        bad(format!(
            "start value {s} of an {:?} is not a whole number",
            v.ty
        ));
    }
    match (v.ty, v.declared) {
        (VarType::Enumeration, None) => bad("an Enumeration needs its declared type".into()),
        (VarType::Enumeration, Some(t)) => {
            if t.items.is_empty() {
                bad(format!("enumeration type {} has no items", t.name));
            }
            let start = v.start.map(|s| s as i64);
            if let Some(why) = start.and_then(|s| v.discrete_violation(s)) {
                bad(format!("start value: {why}"));
            }
            if let Some(other) = vars
                .iter()
                .filter_map(|w| w.declared)
                .find(|o| o.name == t.name && *o != t)
            {
                bad(format!(
                    "enumeration type {} declared twice with other items ({} against {})",
                    t.name,
                    t.listing(),
                    other.listing()
                ));
            }
        }
        (_, Some(t)) => bad(format!(
            "only an Enumeration has a declared type, not this {:?} ({})",
            v.ty, t.name
        )),
        (_, None) => {}
    }
    if v.ty == VarType::Real && !v.unit.is_empty() && units::find(v.unit).is_none() {
        bad(format!(
            "unit \"{}\" is not defined in UnitDefinitions",
            v.unit
        ));
    }
}

/// `ModelStructure`: exactly the outputs, ascending dependencies on knowns only, derivatives
/// of continuous Reals, and the calculated outputs and derivatives as initial unknowns.
fn structure_problems<B>(vars: &[Variable<B>]) -> Vec<String> {
    let mut problems = Vec::new();
    let st = structure(vars);
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect();
    let listed: Vec<usize> = st.outputs.iter().map(|(i, _)| *i).collect();
    if listed != outputs {
        problems.push(format!(
            "ModelStructure/Outputs lists {listed:?}, expected exactly the outputs {outputs:?}"
        ));
    }
    for (index, deps) in &st.outputs {
        let name = vars.get(index - 1).map_or("?", |v| v.name);
        if !deps.is_sorted_by(|a, b| a < b) {
            problems.push(format!(
                "Outputs/Unknown {name}: dependencies not ascending"
            ));
        }
    }
    // The knowns of an output or a state derivative: inputs and continuous states (the
    // variables a state derivative names).
    let state = |k: &Variable<B>| vars.iter().any(|w| w.derivative_of == Some(k.name));
    for (list, unknowns) in [("Outputs", &st.outputs), ("Derivatives", &st.derivatives)] {
        for (index, deps) in unknowns {
            let name = vars.get(index - 1).map_or("?", |v| v.name);
            for d in deps {
                match vars.get(d.wrapping_sub(1)) {
                    Some(k) if k.causality == Causality::Input || state(k) => {}
                    _ => problems.push(format!(
                        "{list}/Unknown {name}: dependency {d} is neither an input nor a continuous state"
                    )),
                }
            }
        }
    }
    for (i, v) in vars.iter().enumerate() {
        if let Some(s) = v.derivative_of {
            match vars.iter().find(|w| w.name == s) {
                Some(w) if w.ty == VarType::Real && w.variability == Variability::Continuous => {}
                _ => problems.push(format!(
                    "variable \"{}\" (index {}): derivative of {s:?}, which is not a continuous Real",
                    v.name,
                    i + 1
                )),
            }
        }
    }
    let expected: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            (v.causality == Causality::Output || v.derivative_of.is_some())
                && v.initial == Initial::Calculated
        })
        .map(|(i, _)| i + 1)
        .collect();
    if st.initial_unknowns != expected {
        problems.push(format!(
            "ModelStructure/InitialUnknowns lists {:?}, expected the calculated outputs and state derivatives {expected:?}",
            st.initial_unknowns
        ));
    }
    problems
}

#[cfg(test)]
mod tests {

    #[test]
    fn structured_names_take_array_subscripts() {
        for ok in [
            "p2",
            "gallery.p1",
            "element[1].p2",
            "a[1,2].b",
            "der(element[4].xPV)",
        ] {
            assert!(structured_name_ok(ok), "{ok}");
        }
        for bad in [
            "element[].p2",
            "element[a].p2",
            "element[1.p2",
            "1x",
            "a..b",
            "element[1]x",
        ] {
            assert!(!structured_name_ok(bad), "{bad}");
        }
    }
    use super::*;
    use protection_valve::fmi::variables::{table, Binding, Counter};

    #[test]
    fn the_table_passes_every_rule() {
        let problems = validate(&table());
        assert!(problems.is_empty(), "{problems:#?}");
    }

    #[test]
    fn broken_tables_give_every_problem_with_its_location() {
        let mut t = table();
        // Three distinct mistakes exporters made: an input with initial, a calculated start,
        // an undefined unit; plus a duplicate name.
        t[0].initial = Initial::Exact;
        let m1 = t.iter().position(|v| v.name == "m1").unwrap_or(0);
        t[m1].start = Some(1.0);
        t[m1 + 1].unit = "furlong";
        let dup = t[2].name;
        t[3].name = dup;
        t.push(Variable {
            name: "broken",
            vr: 999,
            ty: VarType::Integer,
            causality: Causality::Parameter,
            variability: Variability::Continuous,
            initial: Initial::Exact,
            start: None,
            min: None,
            max: None,
            nominal: None,
            unit: "",
            display_unit: None,
            description: String::new(),
            depends_on: Vec::new(),
            derivative_of: None,
            declared: None,
            binding: Binding::Counter(Counter::Steps),
        });
        // An input whose start lies outside its declared bounds.
        let tc = t.iter().position(|v| v.name == "TC").unwrap_or(0);
        t[tc].min = Some(400.0);
        let p = validate(&t);
        let has = |needle: &str| p.iter().any(|m| m.contains(needle));
        assert!(
            has("variable \"sigmaC\" (index 1): causality Input"),
            "{p:#?}"
        );
        assert!(
            has("\"m1\"") && has("must not have a start value"),
            "{p:#?}"
        );
        assert!(has("unit \"furlong\""), "{p:#?}");
        assert!(
            has("\"TC\"") && has("start value 293 is below min 400"),
            "{p:#?}"
        );
        assert!(has("name repeated at index 4"), "{p:#?}");
        assert!(has("\"broken\"") && has("has no description"), "{p:#?}");
        assert!(has("needs a start value"), "{p:#?}");
        assert!(has("an Integer cannot be continuous"), "{p:#?}");
    }
}
