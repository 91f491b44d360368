//! The one macro both standards' export macros (`fmi2_exports!`,
//! `fmi3_exports!`) write their functions with: the `unsafe extern "C"`
//! shell of a call into the layer, and its SAFETY argument, stated once.

/// Defines exported functions of the standard, each a
/// `#[unsafe(no_mangle)] pub unsafe extern "C" fn` whose body, one call of
/// the generic layer, runs in one `unsafe` block; every function gets a
/// `# Safety` section naming the contract of the standard's exports
/// module (`standard = "2.0", module = "fmi_layer::fmi2::exports"`).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_export {
    (standard = $std:literal, module = $module:literal; $(
        $(#[doc = $doc:literal])+
        fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? { $($body:tt)* }
    )+) => {$(
        $(#[doc = $doc])+
        ///
        /// # Safety
        #[doc = concat!(
            "The contract the FMI ", $std, " standard gives the function (module documentation of `",
            $module, "`)."
        )]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
            // SAFETY: the caller keeps the standard's contract for this
            // function, which is the whole contract of what the body calls:
            // one generic function with the host's pointers, and
            // `Handle::from_raw` for the instance (module documentation of
            // the standard's exports module, named in the doc comment).
            unsafe { $($body)* }
        }
    )+};
}
