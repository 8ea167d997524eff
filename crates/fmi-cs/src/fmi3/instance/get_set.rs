//! `fmi3Get*` and `fmi3Set*`: 3.0 value references (the base type's offset plus the table's reference) looked up
//! in the shared index, lengths, settability and limits checked before any value is set.

use super::*;
use crate::fmi2::{BaseType, Kind, Variable, FMI3_TIME_VALUE_REFERENCE, FMI3_VR_STRIDE};

/// The FMI 3.0 type name of a base type's variables (Integer covers Int32 and, for enumerations, Int64).
fn type_name(base: BaseType) -> &'static str {
    match base {
        BaseType::Real => "Float64",
        BaseType::Integer => "Int32 or Enumeration",
        BaseType::Boolean => "Boolean",
        BaseType::String => "String",
        BaseType::Binary => "Binary",
    }
}

#[cold]
fn unknown(vr: u32, what: &str) -> Failure {
    Failure::error(format!("value reference {vr} is unknown: no {what} variable has it."))
}

fn check_lengths(vr: &[u32], n: usize) -> Result<(), Failure> {
    if vr.len() != n {
        return Err(Failure::error(format!(
            "{} value references but nValues = {n}: this FMU has no arrays, so the two must be equal.",
            vr.len()
        )));
    }
    Ok(())
}

fn nan_check(name: &str, x: f64) -> Result<(), Failure> {
    if x.is_nan() {
        return Err(Failure::error(format!("{name} = NaN is invalid: a value must be a number.")));
    }
    Ok(())
}

fn check_range<T: PartialOrd + std::fmt::Display>(
    name: &str,
    x: T,
    min: Option<T>,
    max: Option<T>,
) -> Result<(), Failure> {
    if let Some(lo) = min.filter(|lo| x < *lo) {
        return Err(Failure::error(format!("{name} = {x} is invalid: it is below its min = {lo}.")));
    }
    if let Some(hi) = max.filter(|hi| x > *hi) {
        return Err(Failure::error(format!("{name} = {x} is invalid: it is above its max = {hi}.")));
    }
    Ok(())
}

impl<M: Model> Instance<M> {
    /// The variable of base type `base` with the 3.0 value reference `vr`.
    pub(super) fn variable3(&self, base: BaseType, vr: u32) -> Result<&'static Variable<M>, Failure> {
        let offset = base.fmi3_offset();
        if vr < offset || vr - offset >= FMI3_VR_STRIDE {
            return Err(unknown(vr, type_name(base)));
        }
        match self.index.find(base, vr - offset) {
            Some(i) => Ok(&M::variables()[i]),
            None => Err(unknown(vr, type_name(base))),
        }
    }

    fn get_values<T>(
        &mut self,
        func: Func,
        vr: Arg<&[u32]>,
        values: Arg<&mut [T]>,
        read: impl Fn(&Self, u32) -> Result<T, Failure>,
    ) -> Status {
        let n = vr.as_ref().map_or(0, |vr| vr.len());
        self.call_as(func, func.name(), n, |s| {
            let (vr, values) = (vr?, values?);
            check_lengths(vr, values.len())?;
            for (&r, out) in vr.iter().zip(values.iter_mut()) {
                *out = read(s, r)?;
            }
            Ok(Status::Ok)
        })
    }

    /// Checks every value reference and settability first, then sets one by one.
    fn set_values<T: Copy>(
        &mut self,
        func: Func,
        base: BaseType,
        vr: Arg<&[u32]>,
        values: Arg<&[T]>,
        write: impl Fn(&'static Variable<M>, &mut M, T) -> Result<(), Failure>,
    ) -> Status {
        self.call(func, |s| {
            let (vr, values) = (vr?, values?);
            check_lengths(vr, values.len())?;
            let mut targets = Vec::with_capacity(vr.len());
            for &r in vr {
                if r == FMI3_TIME_VALUE_REFERENCE && base == BaseType::Real {
                    return Err(Failure::error(format!(
                        "time (value reference {r}) cannot be set: it is the independent variable."
                    )));
                }
                let v = s.variable3(base, r)?;
                s.settable(v).map_err(|rule| {
                    Failure::error(format!(
                        "{} (value reference {r}) cannot be set in state {}: {rule}.",
                        v.name, s.state
                    ))
                })?;
                targets.push(v);
            }
            for (v, &x) in targets.into_iter().zip(values) {
                write(v, &mut s.model, x)?;
            }
            if s.state == State::IntermediateUpdateMode && !vr.is_empty() {
                s.inputs_set_inside_step();
            }
            Ok(Status::Ok)
        })
    }

    /// `fmi3GetFloat64` (Real variables, and `time` at [`FMI3_TIME_VALUE_REFERENCE`]). The Real look-up and the
    /// table are fetched once for the whole array, as the 2.0 face does (hosts read every output after every step).
    pub fn get_float64(&mut self, vr: Arg<&[u32]>, values: Arg<&mut [f64]>) -> Status {
        let n = vr.as_ref().map_or(0, |vr| vr.len());
        self.call_as(Func::GetFloat64, "fmi3GetFloat64", n, |s| {
            let (vr, values) = (vr?, values?);
            check_lengths(vr, values.len())?;
            // Real's offset is 0: a 3.0 reference below the stride is the table's own.
            let (lookup, variables) = (s.index.lookup(BaseType::Real), M::variables());
            for (&r, out) in vr.iter().zip(values.iter_mut()) {
                *out = match lookup.find(r).filter(|_| r < FMI3_VR_STRIDE).map(|i| &variables[i].kind) {
                    Some(Kind::Real { get, .. }) => get(&s.model),
                    _ if r == FMI3_TIME_VALUE_REFERENCE => s.model.time(),
                    _ => return Err(unknown(r, "Float64")),
                };
            }
            Ok(Status::Ok)
        })
    }

    /// `fmi3GetInt32` (Integer variables).
    pub fn get_int32(&mut self, vr: Arg<&[u32]>, values: Arg<&mut [i32]>) -> Status {
        self.get_values(Func::GetInt32, vr, values, |s, r| {
            let v = s.variable3(BaseType::Integer, r)?;
            match &v.kind {
                Kind::Integer { get, .. } => Ok(get(&s.model)),
                _ => Err(Failure::error(format!(
                    "{} (value reference {r}) is an Enumeration: read it with fmi3GetInt64.",
                    v.name
                ))),
            }
        })
    }

    /// `fmi3GetInt64` (Enumeration variables).
    pub fn get_int64(&mut self, vr: Arg<&[u32]>, values: Arg<&mut [i64]>) -> Status {
        self.get_values(Func::GetInt64, vr, values, |s, r| {
            let v = s.variable3(BaseType::Integer, r)?;
            match &v.kind {
                Kind::Enumeration { get, .. } => Ok(i64::from(get(&s.model))),
                _ => Err(Failure::error(format!(
                    "{} (value reference {r}) is an Int32: read it with fmi3GetInt32.",
                    v.name
                ))),
            }
        })
    }

    /// `fmi3GetBoolean` (written as bytes 0 and 1).
    pub fn get_boolean(&mut self, vr: Arg<&[u32]>, values: Arg<&mut [u8]>) -> Status {
        self.get_values(Func::GetBoolean, vr, values, |s, r| match &s.variable3(BaseType::Boolean, r)?.kind {
            Kind::Boolean { get, .. } => Ok(u8::from(get(&s.model))),
            _ => Err(unknown(r, "Boolean")),
        })
    }

    /// `fmi3GetString`: the pointers stay valid until the next call on this instance.
    pub fn get_string(&mut self, vr: Arg<&[u32]>, values: Arg<&mut [*const libc::c_char]>) -> Status {
        let n = vr.as_ref().map_or(0, |vr| vr.len());
        self.call_as(Func::GetString, "fmi3GetString", n, |s| {
            let (vr, values) = (vr?, values?);
            check_lengths(vr, values.len())?;
            let mut strings = Vec::with_capacity(vr.len());
            for &r in vr {
                let v = s.variable3(BaseType::String, r)?;
                let Kind::String { get, .. } = &v.kind else { return Err(unknown(r, "String")) };
                strings.push(std::ffi::CString::new(get(&s.model)).map_err(|_| {
                    Failure::error(format!(
                        "{} (value reference {r}) holds a NUL character and cannot be returned as a C string.",
                        v.name
                    ))
                })?);
            }
            for (out, c) in values.iter_mut().zip(&strings) {
                *out = c.as_ptr();
            }
            s.strings = strings;
            Ok(Status::Ok)
        })
    }

    /// `fmi3GetBinary`: the pointers stay valid until the next call on this instance.
    pub fn get_binary(&mut self, vr: Arg<&[u32]>, sizes: Arg<&mut [usize]>, values: Arg<&mut [*const u8]>) -> Status {
        let n = vr.as_ref().map_or(0, |vr| vr.len());
        self.call_as(Func::GetBinary, "fmi3GetBinary", n, |s| {
            let (vr, sizes, values) = (vr?, sizes?, values?);
            check_lengths(vr, values.len())?;
            check_lengths(vr, sizes.len())?;
            let mut binaries = Vec::with_capacity(vr.len());
            for &r in vr {
                let Kind::Binary { get, .. } = &s.variable3(BaseType::Binary, r)?.kind else {
                    return Err(unknown(r, "Binary"));
                };
                binaries.push(get(&s.model).to_vec());
            }
            for ((out, size), b) in values.iter_mut().zip(sizes.iter_mut()).zip(&binaries) {
                *out = b.as_ptr();
                *size = b.len();
            }
            s.binaries = binaries;
            Ok(Status::Ok)
        })
    }

    /// `fmi3GetFloat32`, `fmi3GetInt8` … `fmi3GetUInt64` but Int32 and Int64, `fmi3GetClock`: the FMU has no
    /// variable of these types, so every value reference is unknown (and none is fine).
    pub fn get_absent(&mut self, name: &str, type_name: &str, vr: Arg<&[u32]>) -> Status {
        self.call_as(Func::GetOther, name, 0, |_| match vr?.first() {
            Some(&r) => Err(unknown(r, type_name)),
            None => Ok(Status::Ok),
        })
    }

    /// The setters of [`Instance::get_absent`]'s types.
    pub fn set_absent(&mut self, name: &str, type_name: &str, vr: Arg<&[u32]>) -> Status {
        self.call_as(Func::SetOther, name, 0, |_| match vr?.first() {
            Some(&r) => Err(unknown(r, type_name)),
            None => Ok(Status::Ok),
        })
    }

    /// `fmi3SetFloat64`.
    pub fn set_float64(&mut self, vr: Arg<&[u32]>, values: Arg<&[f64]>) -> Status {
        self.set_values(Func::SetFloat64, BaseType::Real, vr, values, |v, m, x| match &v.kind {
            Kind::Real { min, max, set: Some(set), .. } => {
                nan_check(v.name, x)?;
                check_range(v.name, x, *min, *max)?;
                set(m, x).map_err(Failure::from)
            }
            _ => Err(Failure::error(format!("{} cannot be set as Float64.", v.name))),
        })
    }

    /// `fmi3SetInt32` (Integer variables).
    pub fn set_int32(&mut self, vr: Arg<&[u32]>, values: Arg<&[i32]>) -> Status {
        self.set_values(Func::SetInt32, BaseType::Integer, vr, values, |v, m, x| match &v.kind {
            Kind::Integer { min, max, set: Some(set), .. } => {
                check_range(v.name, x, *min, *max)?;
                set(m, x).map_err(Failure::from)
            }
            Kind::Enumeration { .. } => {
                Err(Failure::error(format!("{} is an Enumeration: set it with fmi3SetInt64.", v.name)))
            }
            _ => Err(Failure::error(format!("{} cannot be set as Int32.", v.name))),
        })
    }

    /// `fmi3SetInt64` (Enumeration variables: the value must be an item).
    pub fn set_int64(&mut self, vr: Arg<&[u32]>, values: Arg<&[i64]>) -> Status {
        self.set_values(Func::SetInt64, BaseType::Integer, vr, values, |v, m, x| match &v.kind {
            Kind::Enumeration { type_name, set: Some(set), .. } => {
                let t = M::info().enum_types.iter().find(|t| t.name == *type_name);
                let item = i32::try_from(x).ok().filter(|x| t.is_none_or(|t| t.items.iter().any(|i| i.value == *x)));
                let Some(x32) = item else {
                    let items: Vec<String> =
                        t.map_or(Vec::new(), |t| t.items.iter().map(|i| format!("{}={}", i.name, i.value)).collect());
                    return Err(Failure::error(format!(
                        "{} = {x} is invalid: it is no item of the enumeration {type_name} ({}).",
                        v.name,
                        items.join(", ")
                    )));
                };
                set(m, x32).map_err(Failure::from)
            }
            Kind::Integer { .. } => Err(Failure::error(format!("{} is an Int32: set it with fmi3SetInt32.", v.name))),
            _ => Err(Failure::error(format!("{} cannot be set as Int64.", v.name))),
        })
    }

    /// `fmi3SetBoolean` (any non-zero byte is true).
    pub fn set_boolean(&mut self, vr: Arg<&[u32]>, values: Arg<&[u8]>) -> Status {
        self.set_values(Func::SetBoolean, BaseType::Boolean, vr, values, |v, m, x| match &v.kind {
            Kind::Boolean { set: Some(set), .. } => set(m, x != 0).map_err(Failure::from),
            _ => Err(Failure::error(format!("{} cannot be set as Boolean.", v.name))),
        })
    }

    /// `fmi3SetString`.
    pub fn set_string(&mut self, vr: Arg<&[u32]>, values: Arg<Vec<&str>>) -> Status {
        let values = values.as_deref().map_err(Clone::clone);
        self.set_values(Func::SetString, BaseType::String, vr, values, |v, m, x| match &v.kind {
            Kind::String { set: Some(set), .. } => set(m, x).map_err(Failure::from),
            _ => Err(Failure::error(format!("{} cannot be set as String.", v.name))),
        })
    }

    /// `fmi3SetBinary`.
    pub fn set_binary(&mut self, vr: Arg<&[u32]>, values: Arg<Vec<&[u8]>>) -> Status {
        let values = values.as_deref().map_err(Clone::clone);
        self.set_values(Func::SetBinary, BaseType::Binary, vr, values, |v, m, x| match &v.kind {
            Kind::Binary { set: Some(set), .. } => set(m, x).map_err(Failure::from),
            _ => Err(Failure::error(format!("{} cannot be set as Binary.", v.name))),
        })
    }
}
