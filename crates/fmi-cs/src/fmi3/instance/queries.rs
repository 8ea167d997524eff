//! FMU states, derivatives and variable dependencies of the 3.0 face, through the shared implementations.

use super::*;
use crate::fmi2::fmu_state::{self, FmuState, FmuStateSlot, Snapshot};
use crate::fmi2::instance::directional_derivative;
use crate::fmi2::{BaseType, Causality, Kind};
use crate::fmi3::types::fmi3DependencyKind;

impl<M: Model> Instance<M> {
    fn snapshot(&self) -> Snapshot<M> {
        Snapshot { state: Self::as_fmi2(self.state), experiment: self.experiment, model: self.model.clone() }
    }

    /// `fmi3GetFMUState`: a new state, or the one in the slot overwritten.
    pub fn get_fmu_state(&mut self, slot: Arg<impl FmuStateSlot<M>>) -> Status {
        self.call(Func::GetFMUState, |s| {
            slot?.store(FmuState::new(s.snapshot()));
            Ok(Status::Ok)
        })
    }

    /// `fmi3SetFMUState`: restores the model, the experiment and the state-machine state.
    pub fn set_fmu_state(&mut self, state: Arg<&FmuState<M>>) -> Status {
        self.call(Func::SetFMUState, |s| {
            let snapshot = state?.snapshot.clone();
            s.model = snapshot.model;
            s.experiment = snapshot.experiment;
            s.transition(Func::SetFMUState, Self::from_fmi2(snapshot.state));
            Ok(Status::Ok)
        })
    }

    /// `fmi3FreeFMUState`: frees the state and sets `*FMUState = NULL`; an empty slot is fine.
    pub fn free_fmu_state(&mut self, slot: Arg<impl FmuStateSlot<M>>) -> Status {
        self.call(Func::FreeFMUState, |_| {
            slot?.free();
            Ok(Status::Ok)
        })
    }

    /// `fmi3SerializedFMUStateSize`.
    pub fn serialized_fmu_state_size(&mut self, state: Arg<&FmuState<M>>, size: Arg<&mut usize>) -> Status {
        self.call(Func::SerializedFMUStateSize, |_| {
            let (state, size) = (state?, size?);
            *size = fmu_state::serialize(&state.snapshot).map_err(Failure::error)?.len();
            Ok(Status::Ok)
        })
    }

    /// `fmi3SerializeFMUState`: the buffer must hold at least `fmi3SerializedFMUStateSize` bytes.
    pub fn serialize_fmu_state(&mut self, state: Arg<&FmuState<M>>, buffer: Arg<&mut [u8]>) -> Status {
        self.call(Func::SerializeFMUState, |_| {
            let (state, buffer) = (state?, buffer?);
            let bytes = fmu_state::serialize(&state.snapshot).map_err(Failure::error)?;
            if buffer.len() < bytes.len() {
                return Err(Failure::error(format!(
                    "size = {} is too small: the serialized FMU state has {} bytes (see fmi3SerializedFMUStateSize).",
                    buffer.len(),
                    bytes.len()
                )));
            }
            buffer[..bytes.len()].copy_from_slice(&bytes);
            Ok(Status::Ok)
        })
    }

    /// `fmi3DeserializeFMUState`: checks the bytes, calls [`Model::after_deserialize`], stores the state.
    pub fn deserialize_fmu_state(&mut self, bytes: Arg<&[u8]>, slot: Arg<impl FmuStateSlot<M>>) -> Status {
        self.call(Func::DeserializeFMUState, |_| {
            let (bytes, mut slot) = (bytes?, slot?);
            let mut snapshot = fmu_state::deserialize::<M>(bytes).map_err(Failure::error)?;
            snapshot.model.after_deserialize()?;
            slot.store(FmuState::new(snapshot));
            Ok(Status::Ok)
        })
    }

    /// 3.0 Float64 value references as the table's Real ones; a variable of another type is named.
    fn reals(&self, vrs: &[u32]) -> Result<Vec<u32>, Failure> {
        vrs.iter()
            .map(|&r| {
                self.variable3(BaseType::Real, r).map(|v| v.value_reference).map_err(|unknown| {
                    match self.any_variable3(r) {
                        Some(v) => Failure::error(format!(
                            "{} (value reference {r}) is not a Float64 variable: derivatives are of and with respect to continuous Float64 variables only.",
                            v.name
                        )),
                        None => unknown,
                    }
                })
            })
            .collect()
    }

    /// The variable of any type with the 3.0 value reference `vr`.
    fn any_variable3(&self, vr: u32) -> Option<&'static crate::fmi2::Variable<M>> {
        [BaseType::Real, BaseType::Integer, BaseType::Boolean, BaseType::String, BaseType::Binary]
            .into_iter()
            .find_map(|b| self.variable3(b, vr).ok())
    }

    fn require(on: bool, capability: &str) -> Result<(), Failure> {
        if on {
            Ok(())
        } else {
            Err(Failure::error(format!("this FMU does not support it ({capability} is false).")))
        }
    }

    /// `fmi3GetDirectionalDerivative`: `sensitivity = J · seed`, as `fmi2GetDirectionalDerivative` computes it.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: Arg<&[u32]>,
        knowns: Arg<&[u32]>,
        seed: Arg<&[f64]>,
        sensitivity: Arg<&mut [f64]>,
    ) -> Status {
        self.call(Func::GetDirectionalDerivative, |s| {
            Self::require(M::info().capabilities.provides_directional_derivative, "providesDirectionalDerivatives")?;
            let (unknowns, knowns, seed, out) = (unknowns?, knowns?, seed?, sensitivity?);
            lengths(knowns.len(), seed.len(), "nSeed")?;
            lengths(unknowns.len(), out.len(), "nSensitivity")?;
            let (u, k) = (s.reals(unknowns)?, s.reals(knowns)?);
            let init = s.state == State::InitializationMode;
            directional_derivative(&s.model, &s.index, init, &u, &k, seed, out)?;
            Ok(Status::Ok)
        })
    }

    /// `fmi3GetAdjointDerivative`: `sensitivity = seedᵀ · J` (one column of `J` per known, from the directional
    /// derivative along that known's unit vector).
    pub fn get_adjoint_derivative(
        &mut self,
        unknowns: Arg<&[u32]>,
        knowns: Arg<&[u32]>,
        seed: Arg<&[f64]>,
        sensitivity: Arg<&mut [f64]>,
    ) -> Status {
        self.call(Func::GetAdjointDerivative, |s| {
            Self::require(M::info().capabilities.provides_adjoint_derivatives, "providesAdjointDerivatives")?;
            let (unknowns, knowns, seed, out) = (unknowns?, knowns?, seed?, sensitivity?);
            lengths(unknowns.len(), seed.len(), "nSeed")?;
            lengths(knowns.len(), out.len(), "nSensitivity")?;
            if let Some(d) = seed.iter().find(|d| !d.is_finite()) {
                return Err(Failure::error(format!("a seed is {d}: it must be a finite number.")));
            }
            let (u, k) = (s.reals(unknowns)?, s.reals(knowns)?);
            let init = s.state == State::InitializationMode;
            let mut column = vec![0.0; u.len()];
            for (j, &known) in k.iter().enumerate() {
                directional_derivative(&s.model, &s.index, init, &u, &[known], &[1.0], &mut column)?;
                out[j] = column.iter().zip(seed).map(|(c, w)| c * w).sum();
            }
            Ok(Status::Ok)
        })
    }

    /// `fmi3GetOutputDerivatives` (first order, from [`Model::rate_view`]).
    pub fn get_output_derivatives(&mut self, vr: Arg<&[u32]>, orders: Arg<&[i32]>, values: Arg<&mut [f64]>) -> Status {
        self.call(Func::GetOutputDerivatives, |s| {
            Self::require(M::info().capabilities.max_output_derivative_order >= 1, "maxOutputDerivativeOrder > 0")?;
            let (vr, orders, values) = (vr?, orders?, values?);
            lengths(vr.len(), values.len(), "nValues")?;
            let view = s.model.rate_view().ok_or_else(|| Failure::error("no output derivatives are available now."))?;
            for ((&r, &o), out) in vr.iter().zip(orders).zip(values.iter_mut()) {
                let v = s.variable3(BaseType::Real, r)?;
                if v.causality != Causality::Output {
                    return Err(Failure::error(format!("{} is not an output: it has no output derivative.", v.name)));
                }
                if o != 1 {
                    return Err(Failure::error(format!(
                        "order {o} for {} is not supported: only first derivatives (order 1) are.",
                        v.name
                    )));
                }
                let Kind::Real { get, .. } = &v.kind else {
                    return Err(Failure::error(format!("{} is not Real.", v.name)));
                };
                *out = get(&view);
            }
            Ok(Status::Ok)
        })
    }

    /// The 3.0 value references `vr` depends on (the table's direct dependencies of outputs on inputs; none for
    /// every other variable).
    fn dependencies_of(&self, vr: u32) -> Result<Vec<u32>, Failure> {
        let v = self
            .any_variable3(vr)
            .ok_or_else(|| Failure::error(format!("value reference {vr} is unknown: no variable has it.")))?;
        let variables = M::variables();
        Ok(v.dependencies
            .iter()
            .filter_map(|d| variables.iter().find(|w| w.name == *d))
            .map(crate::fmi2::fmi3_value_reference)
            .collect())
    }

    /// `fmi3GetNumberOfVariableDependencies`.
    pub fn get_number_of_variable_dependencies(&mut self, vr: u32, n: Arg<&mut usize>) -> Status {
        self.call(Func::GetNumberOfVariableDependencies, |s| {
            let n = n?;
            *n = s.dependencies_of(vr)?.len();
            Ok(Status::Ok)
        })
    }

    /// `fmi3GetVariableDependencies`: scalar variables, so every element index is 0; every kind `fmi3Dependent`.
    pub fn get_variable_dependencies(
        &mut self,
        vr: u32,
        element_of_dependent: Arg<&mut [usize]>,
        independents: Arg<&mut [u32]>,
        element_of_independents: Arg<&mut [usize]>,
        kinds: Arg<&mut [fmi3DependencyKind]>,
    ) -> Status {
        self.call(Func::GetVariableDependencies, |s| {
            let (e, ind, ei, k) = (element_of_dependent?, independents?, element_of_independents?, kinds?);
            let deps = s.dependencies_of(vr)?;
            lengths(deps.len(), ind.len(), "nDependencies")?;
            for (i, d) in deps.into_iter().enumerate() {
                (e[i], ind[i], ei[i], k[i]) = (0, d, 0, fmi3DependencyKind::fmi3Dependent);
            }
            Ok(Status::Ok)
        })
    }
}

fn lengths(expected: usize, given: usize, name: &str) -> Result<(), Failure> {
    if expected != given {
        return Err(Failure::error(format!("{name} = {given} is invalid: it must be {expected}.")));
    }
    Ok(())
}
