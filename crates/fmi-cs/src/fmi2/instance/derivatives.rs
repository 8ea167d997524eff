//! `Instance` methods for the optional derivative functions: `fmi2SetRealInputDerivatives`,
//! `fmi2GetRealOutputDerivatives`, `fmi2GetDirectionalDerivative` (each behind its capability flag).

use super::*;

impl<M: Model> Instance<M> {
    fn require(&self, on: bool, capability: &str) -> Result<(), Failure> {
        if on {
            Ok(())
        } else {
            Err(Failure::error(format!("this FMU does not support it ({capability} is false).")))
        }
    }

    fn check_order(order: i32, name: &str) -> Result<(), Failure> {
        if order == 1 {
            Ok(())
        } else {
            Err(Failure::error(format!(
                "order {order} for {name} is not supported: only first derivatives (order 1) are."
            )))
        }
    }

    /// `fmi2SetRealInputDerivatives`: first derivatives of continuous Real inputs, used over the next steps.
    pub fn set_real_input_derivatives(&mut self, vr: Arg<&[u32]>, order: Arg<&[i32]>, value: Arg<&[f64]>) -> Status {
        self.call(Func::SetRealInputDerivatives, |s| {
            s.require(M::info().capabilities.can_interpolate_inputs, "canInterpolateInputs")?;
            let (vr, order, value) = (vr?, order?, value?);
            Self::check_lengths(vr, value.len())?;
            Self::check_lengths(vr, order.len())?;
            let mut targets = Vec::with_capacity(vr.len());
            for ((&r, &o), &x) in vr.iter().zip(order).zip(value) {
                let v = s.variable(BaseType::Real, r)?;
                if v.causality != Causality::Input || v.variability != Variability::Continuous {
                    return Err(Failure::error(format!(
                        "{} is not a continuous input: it has no input derivative.",
                        v.name
                    )));
                }
                Self::check_order(o, v.name)?;
                if !x.is_finite() {
                    return Err(Failure::error(format!(
                        "der({}) = {x} is invalid: it must be a finite number.",
                        v.name
                    )));
                }
                targets.push((v.name, x));
            }
            for (name, x) in targets {
                s.model.set_input_rate(name, x)?;
            }
            Ok(Status::Ok)
        })
    }

    /// `fmi2GetRealOutputDerivatives`: first time derivatives of Real outputs at the current time.
    pub fn get_real_output_derivatives(
        &mut self,
        vr: Arg<&[u32]>,
        order: Arg<&[i32]>,
        value: Arg<&mut [f64]>,
    ) -> Status {
        self.call(Func::GetRealOutputDerivatives, |s| {
            s.require(M::info().capabilities.max_output_derivative_order >= 1, "maxOutputDerivativeOrder > 0")?;
            let (vr, order, value) = (vr?, order?, value?);
            Self::check_lengths(vr, value.len())?;
            Self::check_lengths(vr, order.len())?;
            let view = s.model.rate_view().ok_or_else(|| Failure::error("no output derivatives are available now."))?;
            for ((&r, &o), out) in vr.iter().zip(order).zip(value.iter_mut()) {
                let v = s.variable(BaseType::Real, r)?;
                if v.causality != Causality::Output {
                    return Err(Failure::error(format!("{} is not an output: it has no output derivative.", v.name)));
                }
                Self::check_order(o, v.name)?;
                let Kind::Real { get, .. } = &v.kind else { unreachable!("a Real value reference is a Real variable") };
                *out = get(&view);
            }
            Ok(Status::Ok)
        })
    }

    /// `fmi2GetDirectionalDerivative`: `dvUnknown = J · dvKnown` for the Jacobian of the unknowns (outputs, or in
    /// initialization mode also calculated parameters) with respect to the knowns (inputs, or in
    /// initialization mode also parameters with initial exact).
    ///
    /// Computed exactly where the dependence is affine, which holds for every output of a linear model with
    /// respect to its inputs: the model is probed at two points along the seed (`k + t·seed`, `k + 2t·seed`)
    /// on clones; an affine map gives `y(2t) − y(0) = 2 (y(t) − y(0))` to rounding, and then
    /// `(y(t) − y(0))/t` is its exact directional derivative. "To rounding" is `1e-9` of the three values'
    /// magnitudes plus 64 ε times the size of the terms each value adds up ([`Model::term_size_view`], read only
    /// where the values alone fail): an output whose terms cancel to about 0 (a pitch at a symmetric start) reads
    /// as rounding noise of its terms, not of itself. A dependence that is not affine is refused with an error
    /// rather than approximated.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: Arg<&[u32]>,
        knowns: Arg<&[u32]>,
        seed: Arg<&[f64]>,
        out: Arg<&mut [f64]>,
    ) -> Status {
        self.call(Func::GetDirectionalDerivative, |s| {
            s.require(M::info().capabilities.provides_directional_derivative, "providesDirectionalDerivative")?;
            let (unknowns, knowns, seed, out) = (unknowns?, knowns?, seed?, out?);
            Self::check_lengths(knowns, seed.len())?;
            Self::check_lengths(unknowns, out.len())?;
            let init = s.state == State::InitializationMode;
            directional_derivative(&s.model, &s.index, init, unknowns, knowns, seed, out)?;
            Ok(Status::Ok)
        })
    }
}

/// The directional derivative `out = J · seed` of `fmi2GetDirectionalDerivative` (method docs), for both faces:
/// `unknowns` and `knowns` are Real value references of the table; `init`: in initialization mode.
#[allow(clippy::too_many_arguments)]
pub(crate) fn directional_derivative<M: Model>(
    model: &M,
    index: &VarIndex,
    init: bool,
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
    out: &mut [f64],
) -> Result<(), Failure> {
    let real = |r: u32| match index.find(BaseType::Real, r) {
        Some(i) => Ok(&M::variables()[i]),
        None => Err(Failure::error(format!("value reference {r} is unknown: no Real variable has it."))),
    };
    let mut readers = Vec::with_capacity(unknowns.len());
    for &r in unknowns {
        let v = real(r)?;
        let ok = v.causality == Causality::Output || (init && v.causality == Causality::CalculatedParameter);
        let Kind::Real { get, .. } = &v.kind else { unreachable!("a Real value reference is a Real variable") };
        if !ok {
            return Err(Failure::error(format!(
                "{} is not an unknown of the Jacobian (an output{}).",
                v.name,
                if init { " or calculated parameter" } else { "" }
            )));
        }
        readers.push(*get);
    }
    let mut writers = Vec::with_capacity(knowns.len());
    for (&r, &d) in knowns.iter().zip(seed) {
        let v = real(r)?;
        let ok = v.causality == Causality::Input
            || (init && v.causality == Causality::Parameter && effective_initial(v) == Some(Initial::Exact));
        let Kind::Real { get, set: Some(set), .. } = &v.kind else {
            return Err(Failure::error(format!("{} cannot be a known of the Jacobian: it cannot be set.", v.name)));
        };
        if !ok {
            return Err(Failure::error(format!(
                "{} is not a known of the Jacobian (an input{}).",
                v.name,
                if init { " or exact parameter" } else { "" }
            )));
        }
        if !d.is_finite() {
            return Err(Failure::error(format!("the seed for {} is {d}: it must be a finite number.", v.name)));
        }
        writers.push((v.name, *get, *set, d));
    }
    if writers.iter().all(|w| w.3 == 0.0) {
        out.iter_mut().for_each(|o| *o = 0.0);
        return Ok(());
    }
    // Step along the seed: a thousandth of each known's scale.
    let t = writers
        .iter()
        .filter(|w| w.3 != 0.0)
        .map(|(_, get, _, d)| 1e-3 * get(model).abs().max(1.0) / d.abs())
        .fold(f64::INFINITY, f64::min);
    let probe = |k: f64| -> Result<M, Failure> {
        let mut m = model.clone();
        for (name, get, set, d) in &writers {
            let x = get(model) + k * t * d;
            set(&mut m, x).map_err(|e| Failure::error(format!("probing {name} = {x}: {e}")))?;
        }
        // All the unknowns are read next, as by a get of that many values.
        m.prepare_reads(readers.len());
        Ok(m)
    };
    let (m1, m2) = (probe(1.0)?, probe(2.0)?);
    let models = [model, &m1, &m2];
    // The term sizes only where the values alone do not show the map affine (a view can cost a copy of the run).
    let mut views: Option<[Option<M>; 3]> = None;
    for (i, get) in readers.iter().enumerate() {
        let [a, b, c] = models.map(get);
        let residual = (c - a - 2.0 * (b - a)).abs();
        let relative = 1e-9 * (a.abs() + b.abs() + c.abs());
        if residual > relative {
            let views = views.get_or_insert_with(|| models.map(|m| m.term_size_view()));
            let size = |k: usize, y: f64| views[k].as_ref().map_or(y.abs(), |v| get(v).abs().max(y.abs()));
            // γ_n ≤ 64 ε for sums of up to 128 terms (Higham), on each value as the residual weighs it (1, −2, 1).
            let rounding = 64.0 * f64::EPSILON * (size(0, a) + 2.0 * size(1, b) + size(2, c));
            if residual > relative + rounding {
                let name = M::variables()[index.find(BaseType::Real, unknowns[i]).expect("checked")].name;
                return Err(Failure::error(format!(
                    "{name} does not depend affinely on the knowns here, so no exact directional derivative is \
                     provided."
                )));
            }
        }
        out[i] = (b - a) / t;
    }
    Ok(())
}
