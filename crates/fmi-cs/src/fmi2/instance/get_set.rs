//! `Instance` methods for `fmi2Get*` and `fmi2Set*`: value references looked up in the model's table,
//! lengths, settability and limits checked before any value is set.

use super::*;

impl<M: Model> Instance<M> {
    pub(super) fn variable(&self, base: BaseType, vr: u32) -> Result<&'static Variable<M>, Failure> {
        match self.index.find(base, vr) {
            Some(i) => Ok(&M::variables()[i]),
            None => Err(unknown_value_reference(base, vr)),
        }
    }

    pub(super) fn check_lengths(vr: &[u32], n: usize) -> Result<(), Failure> {
        // The boundary builds both slices from the same nvr; this guards direct Rust callers.
        if vr.len() != n {
            return Err(Failure::error(format!("{} value references but {n} values were passed.", vr.len())));
        }
        Ok(())
    }

    fn get_values<T>(
        &mut self,
        func: Func,
        base: BaseType,
        vr: Arg<&[u32]>,
        value: Arg<&mut [T]>,
        read: impl Fn(&Kind<M>, &M) -> Option<T>,
    ) -> Status {
        let values = vr.as_ref().map_or(0, |vr| vr.len());
        self.call_reading(func, values, |s| {
            let vr = vr?;
            let value = value?;
            Self::check_lengths(vr, value.len())?;
            // The look-up table of the base type and the variable table, fetched once for the whole array.
            let (lookup, variables) = (s.index.lookup(base), M::variables());
            for (&r, out) in vr.iter().zip(value.iter_mut()) {
                let v = &variables[lookup.find(r).ok_or_else(|| unknown_value_reference(base, r))?];
                *out = read(&v.kind, &s.model).ok_or_else(|| {
                    Failure::error(format!("{} (value reference {r}) cannot be read as {}.", v.name, base_name(base)))
                })?;
            }
            Ok(Status::Ok)
        })
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vr: Arg<&[u32]>, value: Arg<&mut [f64]>) -> Status {
        self.get_values(Func::GetReal, BaseType::Real, vr, value, |k, m| match k {
            Kind::Real { get, .. } => Some(get(m)),
            _ => None,
        })
    }

    /// `fmi2GetInteger` (Integer and Enumeration variables).
    pub fn get_integer(&mut self, vr: Arg<&[u32]>, value: Arg<&mut [i32]>) -> Status {
        self.get_values(Func::GetInteger, BaseType::Integer, vr, value, |k, m| match k {
            Kind::Integer { get, .. } | Kind::Enumeration { get, .. } => Some(get(m)),
            _ => None,
        })
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vr: Arg<&[u32]>, value: Arg<&mut [fmi2Boolean]>) -> Status {
        self.get_values(Func::GetBoolean, BaseType::Boolean, vr, value, |k, m| match k {
            Kind::Boolean { get, .. } => Some(if get(m) { fmi2True } else { fmi2False }),
            _ => None,
        })
    }

    /// `fmi2GetString`: the pointers stay valid until the next `fmi2GetString` on this instance (FMI asks the
    /// importer to copy them before its next call).
    pub fn get_string(&mut self, vr: Arg<&[u32]>, value: Arg<&mut [fmi2String]>) -> Status {
        let values = vr.as_ref().map_or(0, |vr| vr.len());
        self.call_reading(Func::GetString, values, |s| {
            let vr = vr?;
            let value = value?;
            Self::check_lengths(vr, value.len())?;
            let mut strings = Vec::with_capacity(vr.len());
            for &r in vr {
                let v = s.variable(BaseType::String, r)?;
                let Kind::String { get, .. } = &v.kind else {
                    return Err(Failure::error(format!("{} (value reference {r}) cannot be read as String.", v.name)));
                };
                let c = std::ffi::CString::new(get(&s.model)).map_err(|_| {
                    Failure::error(format!(
                        "{} (value reference {r}) holds a NUL character and cannot be returned as a C string.",
                        v.name
                    ))
                })?;
                strings.push(c);
            }
            for (out, c) in value.iter_mut().zip(&strings) {
                *out = c.as_ptr();
            }
            // Moving the CStrings moves no character: the pointers handed out stay valid.
            s.strings = strings;
            Ok(Status::Ok)
        })
    }

    /// Checks every value reference and settability first, then sets one by one.
    fn set_values<T: Copy>(
        &mut self,
        func: Func,
        base: BaseType,
        vr: Arg<&[u32]>,
        value: Arg<&[T]>,
        write: impl Fn(&'static Variable<M>, &mut M, T) -> Result<(), Failure>,
    ) -> Status {
        self.call(func, |s| {
            let vr = vr?;
            let value = value?;
            Self::check_lengths(vr, value.len())?;
            let mut targets = Vec::with_capacity(vr.len());
            for &r in vr {
                let v = s.variable(base, r)?;
                check_settable(v, s.state).map_err(|rule| {
                    Failure::error(format!(
                        "{} (value reference {r}) cannot be set in state {}: {rule}.",
                        v.name, s.state
                    ))
                })?;
                targets.push(v);
            }
            for (v, &x) in targets.into_iter().zip(value) {
                write(v, &mut s.model, x)?;
            }
            Ok(Status::Ok)
        })
    }

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vr: Arg<&[u32]>, value: Arg<&[f64]>) -> Status {
        self.set_values(Func::SetReal, BaseType::Real, vr, value, |v, m, x| match &v.kind {
            Kind::Real { min, max, set: Some(set), .. } => {
                if x.is_nan() {
                    return Err(Failure::error(format!("{} = NaN is invalid: a value must be a number.", v.name)));
                }
                check_range(v.name, x, *min, *max)?;
                set(m, x).map_err(Failure::from)
            }
            _ => Err(Failure::error(format!("{} cannot be set as Real.", v.name))),
        })
    }

    /// `fmi2SetInteger` (Integer and Enumeration variables).
    pub fn set_integer(&mut self, vr: Arg<&[u32]>, value: Arg<&[i32]>) -> Status {
        self.set_values(Func::SetInteger, BaseType::Integer, vr, value, |v, m, x| match &v.kind {
            Kind::Integer { min, max, set: Some(set), .. } => {
                check_range(v.name, x, *min, *max)?;
                set(m, x).map_err(Failure::from)
            }
            Kind::Enumeration { type_name, set: Some(set), .. } => {
                if let Some(t) = M::info().enum_types.iter().find(|t| t.name == *type_name) {
                    if !t.items.iter().any(|i| i.value == x) {
                        let items: Vec<String> = t.items.iter().map(|i| format!("{}={}", i.name, i.value)).collect();
                        return Err(Failure::error(format!(
                            "{} = {x} is invalid: it is no item of the enumeration {type_name} ({}).",
                            v.name,
                            items.join(", ")
                        )));
                    }
                }
                set(m, x).map_err(Failure::from)
            }
            _ => Err(Failure::error(format!("{} cannot be set as Integer.", v.name))),
        })
    }

    /// `fmi2SetBoolean` (any non-zero value is true).
    pub fn set_boolean(&mut self, vr: Arg<&[u32]>, value: Arg<&[fmi2Boolean]>) -> Status {
        self.set_values(Func::SetBoolean, BaseType::Boolean, vr, value, |v, m, x| match &v.kind {
            Kind::Boolean { set: Some(set), .. } => set(m, x != fmi2False).map_err(Failure::from),
            _ => Err(Failure::error(format!("{} cannot be set as Boolean.", v.name))),
        })
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vr: Arg<&[u32]>, value: Arg<Vec<&str>>) -> Status {
        let value = value.as_deref().map_err(Clone::clone);
        self.set_values(Func::SetString, BaseType::String, vr, value, |v, m, x| match &v.kind {
            Kind::String { set: Some(set), .. } => set(m, x).map_err(Failure::from),
            _ => Err(Failure::error(format!("{} cannot be set as String.", v.name))),
        })
    }
}

#[cold]
fn unknown_value_reference(base: BaseType, vr: u32) -> Failure {
    Failure::error(format!("value reference {vr} is unknown: no {} variable has it.", base_name(base)))
}

/// The declared min/max of a Real or Integer variable, with the one sentence naming variable, value and rule.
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
