//! Saved FMU states, owned by the instance that made them. The host holds
//! only an opaque pointer; a pointer is looked up by address among the
//! instance's own states and never dereferenced, so a stale or foreign
//! pointer is refused without being read.

use std::ffi::c_void;

use super::types::FmuState;

/// The FMU states of one instance.
pub struct StateStore<S> {
    states: Vec<Box<S>>,
}

impl<S> Default for StateStore<S> {
    fn default() -> Self {
        Self { states: Vec::new() }
    }
}

fn address<S>(b: &S) -> FmuState {
    b as *const S as *mut c_void
}

impl<S> StateStore<S> {
    /// Keeps `state` and returns the handle the host gets for it.
    pub fn insert(&mut self, state: S) -> FmuState {
        let b = Box::new(state);
        let handle = address(&*b);
        self.states.push(b);
        handle
    }

    fn index(&self, handle: FmuState) -> Option<usize> {
        self.states.iter().position(|b| address(&**b) == handle)
    }

    /// The state behind `handle`, if this store holds it.
    pub fn get(&self, handle: FmuState) -> Option<&S> {
        self.index(handle).map(|i| &*self.states[i])
    }

    /// The state behind `handle`, if this store holds it, to overwrite.
    pub fn get_mut(&mut self, handle: FmuState) -> Option<&mut S> {
        self.index(handle).map(|i| &mut *self.states[i])
    }

    /// Frees the state behind `handle`; false if this store does not hold
    /// it.
    pub fn remove(&mut self, handle: FmuState) -> bool {
        match self.index(handle) {
            Some(i) => {
                self.states.swap_remove(i);
                true
            }
            None => false,
        }
    }

    /// Number of states held.
    pub fn len(&self) -> usize {
        self.states.len()
    }

    /// Whether no state is held.
    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn handles_are_found_by_address_only() {
        let mut store = StateStore::default();
        let a = store.insert(1);
        let b = store.insert(2);
        assert_ne!(a, b);
        assert_eq!(store.get(a), Some(&1));
        *store.get_mut(b).unwrap() = 3;
        assert_eq!(store.get(b), Some(&3));
        let foreign = 0x1000 as FmuState;
        assert_eq!(store.get(foreign), None);
        assert!(store.remove(a));
        assert!(!store.remove(a), "freed twice");
        assert_eq!(store.get(a), None);
        assert_eq!(store.len(), 1);
    }
}
