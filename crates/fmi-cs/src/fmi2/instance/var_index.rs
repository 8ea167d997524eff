//! Value reference → variable: the per-type look-up every get and set goes through, built once per instance,
//! a dense table where the references are small, a binary search where they are not.

use super::*;

/// Value reference → table index of one base type: a dense table indexed by the value reference when the
/// references are small (one load per look-up; FMI hosts look up every output after every step), else the
/// sorted list searched.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum VrLookup {
    /// `slots[vr]` is the table index, or [`VrLookup::NONE`].
    Dense(Vec<u32>),
    /// Sorted by value reference.
    Sorted(Vec<(u32, usize)>),
}

impl VrLookup {
    const NONE: u32 = u32::MAX;

    /// The dense table when it costs at most [`DENSE_SLOTS_PER_VARIABLE`] slots per variable (plus a small floor),
    /// else the sorted list. `sorted` is sorted and free of duplicates.
    fn new(sorted: Vec<(u32, usize)>) -> Self {
        let Some(&(max_vr, _)) = sorted.last() else { return VrLookup::Dense(Vec::new()) };
        let slots = max_vr as usize + 1;
        if slots > DENSE_FLOOR + DENSE_SLOTS_PER_VARIABLE * sorted.len()
            || sorted.iter().any(|e| e.1 >= Self::NONE as usize)
        {
            return VrLookup::Sorted(sorted);
        }
        let mut dense = vec![Self::NONE; slots];
        for (vr, i) in sorted {
            dense[vr as usize] = i as u32;
        }
        VrLookup::Dense(dense)
    }

    #[inline]
    pub(crate) fn find(&self, vr: u32) -> Option<usize> {
        match self {
            VrLookup::Dense(slots) => match slots.get(vr as usize) {
                Some(&i) if i != Self::NONE => Some(i as usize),
                _ => None,
            },
            VrLookup::Sorted(list) => list.binary_search_by_key(&vr, |e| e.0).ok().map(|k| list[k].1),
        }
    }
}

/// A dense look-up table may hold this many slots per variable, beyond [`DENSE_FLOOR`].
const DENSE_SLOTS_PER_VARIABLE: usize = 16;
const DENSE_FLOOR: usize = 1024;

/// Value reference → table index, per base type.
pub(crate) struct VarIndex {
    real: VrLookup,
    integer: VrLookup,
    boolean: VrLookup,
    string: VrLookup,
    binary: VrLookup,
}

impl VarIndex {
    pub(crate) fn build<M>(variables: &[Variable<M>]) -> Result<Self, String> {
        let mut lists: [Vec<(u32, usize)>; 5] = Default::default();
        for (i, v) in variables.iter().enumerate() {
            lists[Self::slot(v.base_type())].push((v.value_reference, i));
        }
        for (list, base) in lists.iter_mut().zip(["Real", "Integer", "Boolean", "String", "Binary"]) {
            list.sort_unstable();
            if let Some(w) = list.windows(2).find(|w| w[0].0 == w[1].0) {
                return Err(format!(
                    "the model's variable table is invalid: {} and {} share the {base} value reference {}.",
                    variables[w[0].1].name, variables[w[1].1].name, w[0].0
                ));
            }
        }
        let [real, integer, boolean, string, binary] = lists.map(VrLookup::new);
        Ok(VarIndex { real, integer, boolean, string, binary })
    }

    fn slot(base: BaseType) -> usize {
        match base {
            BaseType::Real => 0,
            BaseType::Integer => 1,
            BaseType::Boolean => 2,
            BaseType::String => 3,
            BaseType::Binary => 4,
        }
    }

    pub(crate) fn lookup(&self, base: BaseType) -> &VrLookup {
        match base {
            BaseType::Real => &self.real,
            BaseType::Integer => &self.integer,
            BaseType::Boolean => &self.boolean,
            BaseType::String => &self.string,
            BaseType::Binary => &self.binary,
        }
    }

    #[inline]
    pub(crate) fn find(&self, base: BaseType, vr: u32) -> Option<usize> {
        self.lookup(base).find(vr)
    }
}

pub(crate) fn base_name(base: BaseType) -> &'static str {
    match base {
        BaseType::Real => "Real",
        BaseType::Integer => "Integer",
        BaseType::Boolean => "Boolean",
        BaseType::String => "String",
        BaseType::Binary => "Binary",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn variable(base: BaseType, vr: u32) -> Variable<()> {
        let real = Variable::real("v", vr, "", Causality::Local, Variability::Continuous, |_| 0.0, None);
        let kind = match base {
            BaseType::Real => return real,
            BaseType::Integer => Kind::Integer { min: None, max: None, get: |_| 0, set: None },
            BaseType::Boolean => Kind::Boolean { get: |_| false, set: None },
            BaseType::String => Kind::String { get: |_| "", set: None },
            BaseType::Binary => Kind::Binary { get: |_| &[], set: None },
        };
        Variable { kind, ..real }
    }

    /// The look-up as it was: binary search of the sorted list.
    fn searched(sorted: &[(u32, usize)], vr: u32) -> Option<usize> {
        sorted.binary_search_by_key(&vr, |e| e.0).ok().map(|k| sorted[k].1)
    }

    /// Dense tables for small value references, the sorted search for sparse huge ones; either way every declared
    /// value reference of every base type, its neighbours, everything up to past the largest and `u32::MAX` give
    /// the answer of the binary search.
    #[test]
    fn the_look_up_table_answers_as_the_binary_search() {
        let sets: [&[u32]; 6] = [
            &[],
            &[0],
            &[1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 100, 101, 137],
            &[7, 4, 9, 1000, 2],
            &[3, 1 << 20, u32::MAX - 1],
            &[u32::MAX],
        ];
        let bases = [BaseType::Real, BaseType::Integer, BaseType::Boolean, BaseType::String, BaseType::Binary];
        for (k, set) in sets.iter().enumerate() {
            // Each base type gets the set shifted by its position (wrapping), so the four lists differ.
            let table: Vec<Variable<()>> = bases
                .iter()
                .enumerate()
                .flat_map(|(b, &base)| set.iter().map(move |&vr| variable(base, vr.wrapping_add(b as u32))))
                .collect();
            let index = VarIndex::build(&table).expect("no duplicates");
            for base in bases {
                let mut sorted: Vec<(u32, usize)> = table
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| v.base_type() == base)
                    .map(|(i, v)| (v.value_reference, i))
                    .collect();
                sorted.sort_unstable();
                let dense = matches!(index.lookup(base), VrLookup::Dense(_));
                let small = sorted.last().is_none_or(|e| e.0 < 1 << 16);
                assert_eq!(dense, small, "set {k}, {base:?}: dense tables for small value references only");
                let max = sorted.last().map_or(0, |e| e.0);
                let probes = sorted
                    .iter()
                    .flat_map(|e| [e.0.wrapping_sub(1), e.0, e.0.wrapping_add(1)])
                    .chain((0..=max.min(5000)).chain([max.saturating_add(1), 1 << 16, u32::MAX - 1, u32::MAX]));
                for vr in probes {
                    assert_eq!(index.find(base, vr), searched(&sorted, vr), "set {k}, {base:?}, value reference {vr}");
                }
            }
        }
    }

    #[test]
    fn a_shared_value_reference_is_refused() {
        let table = [variable(BaseType::Real, 4), variable(BaseType::Integer, 4), variable(BaseType::Real, 4)];
        let message = VarIndex::build(&table).err().expect("a duplicate");
        assert!(message.contains("share the Real value reference 4"), "{message}");
    }
}
