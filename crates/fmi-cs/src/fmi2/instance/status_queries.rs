//! `fmi2Get*Status`: what this layer can say about a step (it never returns `fmi2Pending`, so little).

use super::*;

impl<M: Model> Instance<M> {
    /// `fmi2GetStatus`: `fmi2DoStepStatus` and `fmi2PendingStatus` only make sense after `fmi2Pending`,
    /// which this FMU never returns: `fmi2Discard`.
    pub fn get_status(&mut self, kind: fmi2StatusKind, value: Arg<&mut fmi2Status>) -> Status {
        self.call(Func::GetStatus, |_| {
            let _ = value?;
            Err(Self::unsupported_status_kind("fmi2GetStatus", kind))
        })
    }

    /// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the FMU's current time; other kinds `fmi2Discard`.
    pub fn get_real_status(&mut self, kind: fmi2StatusKind, value: Arg<&mut f64>) -> Status {
        self.call(Func::GetRealStatus, |s| {
            let value = value?;
            if kind == fmi2StatusKind::fmi2LastSuccessfulTime {
                *value = s.model.time();
                Ok(Status::Ok)
            } else {
                Err(Self::unsupported_status_kind("fmi2GetRealStatus", kind))
            }
        })
    }

    /// `fmi2GetIntegerStatus`: no integer status kind is defined, `fmi2Discard`.
    pub fn get_integer_status(&mut self, kind: fmi2StatusKind, value: Arg<&mut i32>) -> Status {
        self.call(Func::GetIntegerStatus, |_| {
            let _ = value?;
            Err(Self::unsupported_status_kind("fmi2GetIntegerStatus", kind))
        })
    }

    /// `fmi2GetBooleanStatus`: `fmi2Terminated` is `fmi2False` (the layer's models never ask to stop the
    /// simulation; a step that cannot be done returns `fmi2Error`); other kinds `fmi2Discard`.
    pub fn get_boolean_status(&mut self, kind: fmi2StatusKind, value: Arg<&mut fmi2Boolean>) -> Status {
        self.call(Func::GetBooleanStatus, |_| {
            let value = value?;
            if kind == fmi2StatusKind::fmi2Terminated {
                *value = fmi2False;
                Ok(Status::Ok)
            } else {
                Err(Self::unsupported_status_kind("fmi2GetBooleanStatus", kind))
            }
        })
    }

    /// `fmi2GetStringStatus`: `fmi2PendingStatus` only makes sense after `fmi2Pending`: `fmi2Discard`.
    pub fn get_string_status(&mut self, kind: fmi2StatusKind, value: Arg<&mut fmi2String>) -> Status {
        self.call(Func::GetStringStatus, |_| {
            let _ = value?;
            Err(Self::unsupported_status_kind("fmi2GetStringStatus", kind))
        })
    }

    fn unsupported_status_kind(func: &str, kind: fmi2StatusKind) -> Failure {
        let name = match kind {
            fmi2StatusKind::fmi2DoStepStatus => "fmi2DoStepStatus",
            fmi2StatusKind::fmi2PendingStatus => "fmi2PendingStatus",
            fmi2StatusKind::fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime",
            fmi2StatusKind::fmi2Terminated => "fmi2Terminated",
            _ => return Failure::discard(format!("the status kind {} is unknown.", kind.0)),
        };
        Failure::discard(format!(
            "the status kind {name} is not provided by {func}: fmi2DoStep never returns fmi2Pending, so there is no pending step to report on."
        ))
    }
}
