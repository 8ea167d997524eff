//! `Instance` methods for FMU states: get, set, free, and the serialized form (`fmi2SerializeFMUstate` …).

use super::*;

impl<M: Model> Instance<M> {
    fn snapshot(&self) -> Snapshot<M> {
        Snapshot { state: self.state, experiment: self.experiment, model: self.model.clone() }
    }

    fn restore(&mut self, func: Func, snapshot: Snapshot<M>) {
        self.model = snapshot.model;
        self.experiment = snapshot.experiment;
        self.transition(func, snapshot.state);
    }

    /// `fmi2GetFMUstate`: a new state, or the one in the slot overwritten.
    pub fn get_fmu_state(&mut self, slot: Arg<impl FmuStateSlot<M>>) -> Status {
        self.call(Func::GetFMUstate, |s| {
            let mut slot = slot?;
            slot.store(FmuState::new(s.snapshot()));
            Ok(Status::Ok)
        })
    }

    /// `fmi2SetFMUstate`: restores the model, the experiment and the state-machine state.
    pub fn set_fmu_state(&mut self, state: Arg<&FmuState<M>>) -> Status {
        self.call(Func::SetFMUstate, |s| {
            let state = state?;
            s.restore(Func::SetFMUstate, state.snapshot.clone());
            Ok(Status::Ok)
        })
    }

    /// `fmi2FreeFMUstate`: frees the state and sets `*FMUstate = NULL`; an empty slot is fine.
    pub fn free_fmu_state(&mut self, slot: Arg<impl FmuStateSlot<M>>) -> Status {
        self.call(Func::FreeFMUstate, |_| {
            slot?.free();
            Ok(Status::Ok)
        })
    }

    /// `fmi2SerializedFMUstateSize`.
    pub fn serialized_fmu_state_size(&mut self, state: Arg<&FmuState<M>>, size: Arg<&mut usize>) -> Status {
        self.call(Func::SerializedFMUstateSize, |_| {
            let state = state?;
            let size = size?;
            *size = fmu_state::serialize(&state.snapshot).map_err(Failure::error)?.len();
            Ok(Status::Ok)
        })
    }

    /// `fmi2SerializeFMUstate`: the buffer must hold at least `fmi2SerializedFMUstateSize` bytes.
    pub fn serialize_fmu_state(&mut self, state: Arg<&FmuState<M>>, buffer: Arg<&mut [u8]>) -> Status {
        self.call(Func::SerializeFMUstate, |_| {
            let state = state?;
            let buffer = buffer?;
            let bytes = fmu_state::serialize(&state.snapshot).map_err(Failure::error)?;
            if buffer.len() < bytes.len() {
                return Err(Failure::error(format!(
                    "size = {} is too small: the serialized FMU state has {} bytes (see fmi2SerializedFMUstateSize).",
                    buffer.len(),
                    bytes.len()
                )));
            }
            buffer[..bytes.len()].copy_from_slice(&bytes);
            Ok(Status::Ok)
        })
    }

    /// `fmi2DeSerializeFMUstate`: checks the bytes, calls [`Model::after_deserialize`], and stores the state in
    /// the slot (a new state, or the one in the slot overwritten). The instance itself is unchanged.
    pub fn deserialize_fmu_state(&mut self, bytes: Arg<&[u8]>, slot: Arg<impl FmuStateSlot<M>>) -> Status {
        self.call(Func::DeSerializeFMUstate, |_| {
            let bytes = bytes?;
            let mut slot = slot?;
            let mut snapshot = fmu_state::deserialize::<M>(bytes).map_err(Failure::error)?;
            snapshot.model.after_deserialize()?;
            slot.store(FmuState::new(snapshot));
            Ok(Status::Ok)
        })
    }
}
