//! A process-wide map of immutable values, shared by the instances of one process (in any threads), bounded in
//! bytes and evicting the least recently used entry. Values are computed outside the lock, so instances that miss
//! at once compute in parallel (the same key computes the same bits, so whichever insert wins is the same value).
use std::collections::{BTreeMap, HashMap};
use std::hash::Hash;
use std::sync::{Arc, Mutex, MutexGuard, TryLockError};

/// Bytes counted per entry on top of its value: the map's and the order's bookkeeping.
const ENTRY_OVERHEAD: usize = 96;

/// What a store holds and has answered.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StoreStats {
    pub entries: usize,
    /// Bytes counted against the limit (values and [`ENTRY_OVERHEAD`]).
    pub bytes: usize,
    pub limit: usize,
    pub hits: u64,
    pub misses: u64,
}

pub struct SharedLru<K, V> {
    inner: Mutex<Inner<K, V>>,
}

struct Entry<V> {
    value: Arc<V>,
    bytes: usize,
    used: u64,
}

struct Inner<K, V> {
    map: HashMap<K, Entry<V>>,
    /// Last use → key, oldest first.
    order: BTreeMap<u64, K>,
    clock: u64,
    stats: StoreStats,
}

impl<K: Hash + Eq + Clone, V> SharedLru<K, V> {
    pub fn new(limit: usize) -> Self {
        let stats = StoreStats { limit, ..StoreStats::default() };
        SharedLru { inner: Mutex::new(Inner { map: HashMap::new(), order: BTreeMap::new(), clock: 0, stats }) }
    }

    /// A panic elsewhere while the lock was held leaves the maps consistent (every update is completed before
    /// anything can panic), so a poisoned lock is used as it is.
    fn lock(&self) -> MutexGuard<'_, Inner<K, V>> {
        self.inner.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// The value of `key`, computed by `make` (outside the lock) and kept if it is not there; `bytes` is its size.
    pub fn get_or_insert_with(&self, key: K, make: impl FnOnce() -> V, bytes: impl FnOnce(&V) -> usize) -> Arc<V> {
        if let Some(v) = self.lock().get(&key) {
            return v;
        }
        let value = Arc::new(make());
        let size = bytes(&value) + ENTRY_OVERHEAD;
        self.lock().insert(key, value, size)
    }

    /// Changes the byte limit (evicting down to it); 0 keeps nothing.
    pub fn set_limit(&self, limit: usize) {
        let mut inner = self.lock();
        inner.stats.limit = limit;
        inner.evict_to(limit);
    }

    /// Drops every entry (values still held by an instance live on there) and zeroes the counts.
    pub fn clear(&self) {
        let mut inner = self.lock();
        inner.evict_to(0);
        inner.stats = StoreStats { limit: inner.stats.limit, ..StoreStats::default() };
    }

    pub fn stats(&self) -> StoreStats {
        self.lock().stats
    }

    /// Gives every entry's memory and the maps' own back (new, unallocated maps), for the library's unload.
    /// Never blocks and never panics: if another thread holds the lock (a thread that Windows ended at process
    /// exit still holds it), the store is left as it is and `false` returned.
    pub fn release(&self) -> bool {
        let mut inner = match self.inner.try_lock() {
            Ok(inner) => inner,
            Err(TryLockError::Poisoned(poisoned)) => poisoned.into_inner(),
            Err(TryLockError::WouldBlock) => return false,
        };
        // The same hasher: a new RandomState would read the thread's keys, at exit or unload.
        let hasher = inner.map.hasher().clone();
        let map = std::mem::replace(&mut inner.map, HashMap::with_hasher(hasher));
        let order = std::mem::take(&mut inner.order);
        inner.stats = StoreStats { limit: inner.stats.limit, ..StoreStats::default() };
        drop(inner);
        drop((map, order));
        true
    }
}

impl<K: Hash + Eq + Clone, V> Inner<K, V> {
    fn touch(&mut self) -> u64 {
        self.clock += 1;
        self.clock
    }

    fn get(&mut self, key: &K) -> Option<Arc<V>> {
        let now = self.touch();
        let Some(e) = self.map.get_mut(key) else {
            self.stats.misses += 1;
            return None;
        };
        self.stats.hits += 1;
        let key = self.order.remove(&e.used).expect("every entry is in the order");
        e.used = now;
        self.order.insert(now, key);
        Some(e.value.clone())
    }

    /// Keeps `value` unless an equal key came in meanwhile (then that one is returned) or it alone exceeds the
    /// limit (then it is returned, not kept).
    fn insert(&mut self, key: K, value: Arc<V>, bytes: usize) -> Arc<V> {
        if let Some(e) = self.map.get(&key) {
            return e.value.clone();
        }
        let limit = self.stats.limit;
        if bytes > limit {
            return value;
        }
        self.evict_to(limit - bytes);
        let used = self.touch();
        self.order.insert(used, key.clone());
        self.map.insert(key, Entry { value: value.clone(), bytes, used });
        self.stats.bytes += bytes;
        self.stats.entries += 1;
        value
    }

    fn evict_to(&mut self, bytes: usize) {
        while self.stats.bytes > bytes {
            let (_, key) = self.order.pop_first().expect("bytes are counted only for entries");
            let e = self.map.remove(&key).expect("every key in the order is in the map");
            self.stats.bytes -= e.bytes;
            self.stats.entries -= 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{SharedLru, ENTRY_OVERHEAD};

    fn value(n: usize) -> Vec<u8> {
        vec![n as u8; n]
    }

    #[test]
    fn keeps_within_the_limit_evicting_the_least_recently_used() {
        // Room for three entries of 100 bytes.
        let store = SharedLru::<u32, Vec<u8>>::new(3 * (100 + ENTRY_OVERHEAD));
        let mut made = Vec::new();
        let mut get = |k: u32| {
            let v = store.get_or_insert_with(
                k,
                || {
                    made.push(k);
                    value(100)
                },
                Vec::len,
            );
            assert_eq!(*v, value(100));
        };
        for k in [1, 2, 3, 1, 4, 1, 2] {
            get(k);
        }
        // 4 evicts 2 (1 was used after it); 2 then evicts 3, the oldest.
        assert_eq!(made, [1, 2, 3, 4, 2]);
        let s = store.stats();
        assert_eq!((s.entries, s.bytes, s.hits, s.misses), (3, 3 * (100 + ENTRY_OVERHEAD), 2, 5));
    }

    #[test]
    fn a_value_above_the_limit_is_returned_not_kept_and_zero_keeps_nothing() {
        let store = SharedLru::<u32, Vec<u8>>::new(50);
        assert_eq!(*store.get_or_insert_with(1, || value(10), Vec::len), value(10));
        assert_eq!(store.stats().entries, 0);
        store.set_limit(1000);
        store.get_or_insert_with(1, || value(10), Vec::len);
        store.get_or_insert_with(2, || value(10), Vec::len);
        assert_eq!(store.stats().entries, 2);
        store.set_limit(0);
        assert_eq!((store.stats().entries, store.stats().bytes), (0, 0));
    }

    #[test]
    fn release_gives_the_maps_back_and_keeps_the_limit() {
        let store = SharedLru::<u32, Vec<u8>>::new(1 << 20);
        for k in 0..100 {
            store.get_or_insert_with(k, || value(10), Vec::len);
        }
        let held = store.get_or_insert_with(7, || value(99), Vec::len);
        assert!(store.release());
        let inner = store.lock();
        assert_eq!((inner.map.capacity(), inner.order.len()), (0, 0), "new maps, not cleared ones");
        assert_eq!(inner.stats, super::StoreStats { limit: 1 << 20, ..Default::default() });
        drop(inner);
        // A value an instance still holds lives on; the store makes the next one afresh.
        assert_eq!(*held, value(10));
        assert_eq!(*store.get_or_insert_with(7, || value(11), Vec::len), value(11));
    }

    #[test]
    fn release_neither_blocks_nor_panics_on_a_held_or_poisoned_lock() {
        let store = SharedLru::<u32, Vec<u8>>::new(1 << 20);
        store.get_or_insert_with(1, || value(10), Vec::len);
        let held = store.lock();
        std::thread::scope(|s| assert!(!s.spawn(|| store.release()).join().unwrap()));
        drop(held);
        assert_eq!(store.stats().entries, 1, "left as it was");
        let poison = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let _guard = store.lock();
            panic!("poisons the lock");
        }));
        assert!(poison.is_err() && store.inner.is_poisoned());
        assert!(store.release());
        assert_eq!(store.stats().entries, 0);
    }

    #[test]
    fn threads_share_one_value_per_key() {
        use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};
        use std::sync::{Arc, Barrier};
        let store = SharedLru::<u32, Vec<u8>>::new(1 << 20);
        let made = AtomicUsize::new(0);
        // Key 0 first: each thread's `make` waits for all four, so all four miss it at once and race to insert.
        let all_missed = Barrier::new(4);
        let held: Vec<Vec<Arc<Vec<u8>>>> = std::thread::scope(|s| {
            let threads: Vec<_> = (0..4u32)
                .map(|t| {
                    let (store, made, all_missed) = (&store, &made, &all_missed);
                    s.spawn(move || {
                        let make = |k: u32| {
                            made.fetch_add(1, Relaxed);
                            value(k as usize)
                        };
                        let zero = store.get_or_insert_with(
                            0,
                            || {
                                all_missed.wait();
                                make(0)
                            },
                            Vec::len,
                        );
                        let mut first: Vec<Option<Arc<Vec<u8>>>> = vec![None; 50];
                        first[0] = Some(zero);
                        for i in 0..2000u32 {
                            let k = (i * 7 + t) % 50;
                            let v = store.get_or_insert_with(k, || make(k), Vec::len);
                            assert_eq!(*v, value(k as usize));
                            let kept = first[k as usize].get_or_insert_with(|| v.clone());
                            assert!(Arc::ptr_eq(kept, &v), "thread {t} got two values of key {k}");
                        }
                        first.into_iter().map(|v| v.expect("every key is visited")).collect()
                    })
                })
                .collect();
            threads.into_iter().map(|h| h.join().unwrap()).collect()
        });
        // the race happened (four values made for key 0, one for each other key at least), yet every thread holds
        // the one kept value of each key
        assert!(made.load(Relaxed) >= 4 + 49, "{} values made", made.load(Relaxed));
        for k in 0..50 {
            for (t, values) in held.iter().enumerate().skip(1) {
                assert!(Arc::ptr_eq(&values[k], &held[0][k]), "threads 0 and {t} hold different values of key {k}");
            }
        }
        let s = store.stats();
        assert_eq!(s.entries, 50);
        assert_eq!(s.hits + s.misses, 4 + 8000);
    }
}
