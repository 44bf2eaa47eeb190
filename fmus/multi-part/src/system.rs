//! The gallery and its elements as one [`System`] for the stiff solver, driven by inputs a
//! master sets between steps ([`Driven`]).

use hybrid_solver::snapshot::{Codec, ReadError, Reader, Writer};
use hybrid_solver::{Driven, System};
use valve_model::gallery::{ElementInputs, Gallery, GalleryInputs, NE, NG};
use valve_model::mode::Mode;
use valve_model::mode::{MvRegion, PvRegion};
use valve_model::scales;
use valve_model::state::q;
use valve_model::surfaces::{N_LOCATED, SURFACES};

/// The mass accounted through each port, as quadratures: the supply into the gallery, then
/// for each element its circuit port, its magnet valve's exhaust and its leak.
pub const PORTS_PER_ELEMENT: usize = 3;

/// `K` elements on one gallery with the inputs held over the current interval; `N` is the
/// state's length, `2 + 9*K`.
#[derive(Clone, Debug, PartialEq)]
pub struct GallerySystem<const K: usize, const N: usize> {
    pub model: Gallery<K>,
    pub inputs: GalleryInputs<K>,
    /// the physical scale of each state ([`scales`], each element's own and the gallery's
    /// from the first element's view of it)
    scale: [f64; N],
}

impl<const K: usize, const N: usize> GallerySystem<K, N> {
    pub fn new(model: Gallery<K>, inputs: GalleryInputs<K>) -> Self {
        const {
            assert!(
                N == NG + NE * K,
                "a gallery's state is m1, p1 and nine per element"
            )
        };
        let mut scale = [1.0; N];
        for i in 0..K {
            let Some(p) = model.view(i) else { continue };
            for (k, s) in scales::scales(p).into_iter().enumerate() {
                if let Some(slot) = scale.get_mut(Gallery::<K>::index(i, k)) {
                    *slot = s;
                }
            }
        }
        GallerySystem {
            model,
            inputs,
            scale,
        }
    }

    /// The flows through the ports, in the quadratures' order.
    fn port_flows<const Q: usize>(&self, x: &[f64; N], modes: &[Mode; K]) -> [f64; Q] {
        const {
            assert!(
                Q == 1 + PORTS_PER_ELEMENT * K,
                "the supply and three ports per element"
            )
        };
        let mut z = [0.0; Q];
        if let Some(slot) = z.first_mut() {
            *slot = self.inputs.sigma_c;
        }
        for i in 0..K {
            let Some(e) = self.model.evaluate_element(x, &self.inputs, modes, i) else {
                continue;
            };
            let flows = [e.sigma_s, e.sigma_mv_exh, e.sigma_leak];
            for (slot, f) in z.iter_mut().skip(1 + PORTS_PER_ELEMENT * i).zip(flows) {
                *slot = f;
            }
        }
        z
    }
}

impl<const K: usize, const N: usize, const M: usize, const Q: usize> System<N, M, Q>
    for GallerySystem<K, N>
{
    type Mode = [Mode; K];

    fn rhs(&self, x: &[f64; N], modes: [Mode; K]) -> [f64; N] {
        self.model.rhs(x, &self.inputs, &modes)
    }

    fn rhs_and_jacobian(&self, x: &[f64; N], modes: [Mode; K]) -> ([f64; N], [[f64; N]; N]) {
        self.model.rhs_and_jacobian(x, &self.inputs, &modes)
    }

    fn rhs_and_quadratures(&self, x: &[f64; N], modes: [Mode; K]) -> ([f64; N], [f64; Q]) {
        (
            self.model.rhs(x, &self.inputs, &modes),
            self.port_flows(x, &modes),
        )
    }

    fn rhs_jacobian_and_quadratures(
        &self,
        x: &[f64; N],
        modes: [Mode; K],
    ) -> ([f64; N], [[f64; N]; N], [f64; Q], [[f64; N]; Q]) {
        let (f, jac, vents) = self.model.rhs_jacobian_and_vents(x, &self.inputs, &modes);
        // The supply is an input, held: its gradient is zero.
        let mut z = [0.0; Q];
        let mut dz = [[0.0; N]; Q];
        if let Some(slot) = z.first_mut() {
            *slot = self.inputs.sigma_c;
        }
        let flows = vents.iter().flatten();
        for ((slot, grad), (flow, d)) in z.iter_mut().zip(dz.iter_mut()).skip(1).zip(flows) {
            (*slot, *grad) = (*flow, *d);
        }
        (f, jac, z, dz)
    }

    fn indicators(&self, x: &[f64; N]) -> [f64; M] {
        self.model.indicators(x)
    }

    fn mode_side(&self, modes: [Mode; K], k: usize) -> bool {
        Gallery::<K>::mode_side(&modes, k)
    }

    fn mode_after(&self, modes: [Mode; K], k: usize, upward: bool) -> [Mode; K] {
        Gallery::<K>::mode_after(&modes, k, upward)
    }

    fn check(&self, x: &[f64; N]) -> Result<(), String> {
        self.model.check(x).map_err(|e| e.0)
    }

    fn is_valid(&self, x: &[f64; N]) -> bool {
        self.model.is_valid(x)
    }

    fn atol(&self, rtol: f64) -> [f64; N] {
        let mut a = [0.0; N];
        for i in 0..K {
            let mut own = [0.0; valve_model::state::NQ];
            for (k, slot) in own.iter_mut().enumerate() {
                *slot = self
                    .scale
                    .get(Gallery::<K>::index(i, k))
                    .copied()
                    .unwrap_or(1.0);
            }
            for (k, t) in scales::atol(&own, rtol).into_iter().enumerate() {
                if let Some(slot) = a.get_mut(Gallery::<K>::index(i, k)) {
                    *slot = t;
                }
            }
        }
        a
    }

    fn surface_name(&self, k: usize) -> String {
        let name = SURFACES
            .get(k % N_LOCATED)
            .map_or("a located surface", |s| s.name);
        format!("element {}: {name}", k / N_LOCATED + 1)
    }
}

/// The index of element `i`'s state `q` (one of [`q`]'s; `m1` and `p1` the gallery's).
pub const fn index<const K: usize>(i: usize, state: usize) -> usize {
    Gallery::<K>::index(i, state)
}

/// The gallery's pressure's index.
pub const P_GALLERY: usize = q::P1;

/// Change of an input, relative to the larger of its values and its nominal, below which it
/// counts as round-off (the single valve's rule: a master interpolating a constant input
/// hands over values a few ulps apart).
pub const ROUND_OFF: f64 = 1e-13;

impl<const K: usize, const N: usize, const M: usize, const Q: usize> Driven<N, M, Q>
    for GallerySystem<K, N>
{
    type Inputs = GalleryInputs<K>;

    fn inputs(&self) -> &GalleryInputs<K> {
        &self.inputs
    }

    fn set_inputs(&mut self, inputs: GalleryInputs<K>) {
        self.inputs = inputs;
    }

    fn inputs_differ(a: &GalleryInputs<K>, b: &GalleryInputs<K>) -> bool {
        let differ = |x: f64, y: f64, nominal: f64| {
            (x - y).abs() > ROUND_OFF * x.abs().max(y.abs()).max(nominal)
        };
        let supply = [
            (a.sigma_c, b.sigma_c, 0.01),
            (a.t_c, b.t_c, 293.0),
            (a.t_env, b.t_env, 293.0),
            (a.p_env, b.p_env, 1e5),
        ];
        let element = |e: &ElementInputs, f: &ElementInputs| {
            differ(e.sigma_s, f.sigma_s, 0.01)
                || differ(e.t_s, f.t_s, 293.0)
                || differ(e.p_circuit, f.p_circuit, 1e5)
                || differ(e.u, f.u, 24.0)
        };
        supply.iter().any(|(x, y, n)| differ(*x, *y, *n))
            || a.elements
                .iter()
                .zip(b.elements.iter())
                .any(|(e, f)| element(e, f))
    }
}

/// The modes' byte code in FMU states and the solver's snapshot: each element's piston region
/// then its magnet valve region.
pub struct ModesBytes;

impl<const K: usize> Codec<[Mode; K]> for ModesBytes {
    fn write(modes: &[Mode; K], w: &mut Writer) {
        for m in modes {
            w.b(m.pv.index() as u8);
            w.b(m.mv.index() as u8);
        }
    }

    fn read(r: &mut Reader<'_>) -> Result<[Mode; K], ReadError> {
        let mut modes = [Mode {
            pv: PvRegion::Seated,
            mv: MvRegion::Released,
        }; K];
        for m in &mut modes {
            m.pv = r.code("piston region code", &PvRegion::ALL)?;
            m.mv = r.code("magnet valve region code", &MvRegion::ALL)?;
        }
        Ok(modes)
    }
}
