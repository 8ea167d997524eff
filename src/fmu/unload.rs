//! The process-wide stores are statics of this library: when an importer unloads it (fmpy dlclose()s it after
//! every simulate_fmu, Windows' FreeLibrary, macOS' dlclose) their heap would stay allocated and unreachable, one
//! set per load. This hook gives it back at unload, and harmlessly at process exit.

// `at_module_exit` on every platform: registered with the library's own handle (`__cxa_atexit` with its DSO
// handle; the DLL's own `atexit` table on Windows), so it runs when this library goes, not only at process exit.
dtor::declarative::dtor! {
    #[dtor(unsafe, method = at_module_exit)]
    fn release_shared_stores_at_unload() {
        // No panic may leave an exit hook: the FMI layer's one guard, though release_shared_stores neither panics
        // nor blocks.
        let _ = fmi_cs::ffi_guard!(|_message: String| false, crate::ride::release_shared_stores());
    }
}
