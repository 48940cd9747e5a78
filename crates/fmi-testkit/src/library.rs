//! Loading an FMU's shared library as an importer does, on every platform the FMUs are
//! built for: `dlopen`/`dlsym` on Linux and macOS, `LoadLibraryW`/`GetProcAddress` on
//! Windows. The tables of [`load_once`] stay loaded for the life of the test process;
//! [`Library::close`] unloads a library opened with [`Library::open`] (`dlclose`,
//! `FreeLibrary`), as an importer does when it is done with an FMU.

use std::ffi::{CString, c_void};
use std::path::{Path, PathBuf};

/// A loaded library's handle.
#[derive(Clone, Copy, Debug)]
pub struct Library(*mut c_void);

// SAFETY: a module handle is a process-wide value; dlsym/GetProcAddress are thread-safe.
unsafe impl Send for Library {}
unsafe impl Sync for Library {}

/// The file name of the cdylib of crate `name` on the platform this test runs on
/// (`helical_gear_rotor` → `libhelical_gear_rotor.so`, `helical_gear_rotor.dll`,
/// `libhelical_gear_rotor.dylib`).
pub fn cdylib_file_name(name: &str) -> String {
    format!(
        "{}{name}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    )
}

/// The cdylib `file` that cargo built for this test binary: next to it in `deps/` (where
/// `cargo test` rebuilds it) or one level up (where `cargo build` copies it), `deps/` first
/// so that the tested library is never stale.
pub fn library_path(file: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test binary's path");
    let deps = exe.parent().expect("the test binary's directory");
    let dirs = [Some(deps), deps.parent()];
    for dir in dirs.into_iter().flatten() {
        let p = dir.join(file);
        if p.exists() {
            return p;
        }
    }
    panic!(
        "{file} not found next to {}; `cargo test` builds it (crate-type cdylib)",
        exe.display()
    );
}

impl Library {
    /// Loads the library at `path`; panics with the loader's reason if it cannot.
    pub fn open(path: &Path) -> Library {
        match open(path) {
            Ok(p) => Library(p),
            Err(e) => panic!("cannot load {}: {e}", path.display()),
        }
    }

    /// Unloads the library (`dlclose`, `FreeLibrary`); panics with the loader's reason if
    /// it cannot.
    ///
    /// # Safety
    /// No instance of the library is alive, and no function or table resolved from it is
    /// called afterwards.
    pub unsafe fn close(self) {
        // SAFETY: the caller's contract; a live handle from `open`.
        if let Err(e) = unsafe { close(self.0) } {
            panic!("cannot unload the library: {e}");
        }
    }

    /// The address of `symbol`, or NULL when the library does not export it.
    pub fn symbol(&self, symbol: &str) -> *mut c_void {
        let name = CString::new(symbol).expect("a symbol name has no NUL");
        // SAFETY: a live handle from `open`, a NUL-terminated name.
        unsafe { lookup(self.0, &name) }
    }
}

#[cfg(unix)]
fn open(path: &Path) -> Result<*mut c_void, String> {
    use std::os::unix::ffi::OsStrExt;
    let c = CString::new(path.as_os_str().as_bytes()).map_err(|e| e.to_string())?;
    // SAFETY: a NUL-terminated path; the flags are the importer's usual ones.
    let lib = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
    if lib.is_null() {
        return Err(dlerror_text());
    }
    Ok(lib)
}

#[cfg(unix)]
unsafe fn lookup(lib: *mut c_void, name: &CString) -> *mut c_void {
    // SAFETY: forwarded.
    unsafe { libc::dlsym(lib, name.as_ptr()) }
}

#[cfg(unix)]
unsafe fn close(lib: *mut c_void) -> Result<(), String> {
    // SAFETY: forwarded.
    match unsafe { libc::dlclose(lib) } {
        0 => Ok(()),
        _ => Err(dlerror_text()),
    }
}

#[cfg(unix)]
fn dlerror_text() -> String {
    // SAFETY: dlerror returns NULL or a NUL-terminated message.
    let e = unsafe { libc::dlerror() };
    if e.is_null() {
        "no reason given".into()
    } else {
        // SAFETY: non-null, NUL-terminated.
        unsafe { std::ffi::CStr::from_ptr(e) }
            .to_string_lossy()
            .into_owned()
    }
}

#[cfg(windows)]
#[link(name = "kernel32")]
unsafe extern "system" {
    fn LoadLibraryW(name: *const u16) -> *mut c_void;
    fn FreeLibrary(module: *mut c_void) -> i32;
    fn GetProcAddress(module: *mut c_void, name: *const std::ffi::c_char) -> *mut c_void;
    fn GetLastError() -> u32;
}

#[cfg(windows)]
fn open(path: &Path) -> Result<*mut c_void, String> {
    use std::os::windows::ffi::OsStrExt;
    let wide: Vec<u16> = path.as_os_str().encode_wide().chain([0]).collect();
    // SAFETY: a NUL-terminated UTF-16 path.
    let lib = unsafe { LoadLibraryW(wide.as_ptr()) };
    if lib.is_null() {
        // SAFETY: no arguments.
        return Err(format!("LoadLibraryW failed (error {})", unsafe {
            GetLastError()
        }));
    }
    Ok(lib)
}

#[cfg(windows)]
unsafe fn close(lib: *mut c_void) -> Result<(), String> {
    // SAFETY: forwarded.
    if unsafe { FreeLibrary(lib) } == 0 {
        // SAFETY: no arguments.
        return Err(format!("FreeLibrary failed (error {})", unsafe {
            GetLastError()
        }));
    }
    Ok(())
}

#[cfg(windows)]
unsafe fn lookup(lib: *mut c_void, name: &CString) -> *mut c_void {
    // SAFETY: forwarded.
    unsafe { GetProcAddress(lib, name.as_ptr()) }
}

/// `fmu_api!(Table { symbol: fn type, … })`: the struct `Table` of a library's C functions,
/// each resolved by name (`Table::load`) and checked present, and `Table::COUNT`, the
/// number of symbols.
#[macro_export]
macro_rules! fmu_api {
    ($api:ident { $($name:ident : $ty:ty),* $(,)? }) => {
        pub struct $api { $(pub $name: $ty,)* }
        impl $api {
            /// Every symbol, resolved from `lib`.
            ///
            /// # Safety
            /// `lib` exports these symbols with exactly these C signatures.
            pub unsafe fn load(lib: $crate::library::Library) -> $api {
                $api { $($name: {
                    let p = lib.symbol(stringify!($name));
                    assert!(!p.is_null(), "symbol {} missing", stringify!($name));
                    // SAFETY: the caller's contract: this symbol has this signature.
                    unsafe { std::mem::transmute::<*mut std::ffi::c_void, $ty>(p) }
                },)* }
            }
            /// How many symbols the table resolves.
            pub const COUNT: usize = [$(stringify!($name)),*].len();
        }
    };
}

/// A table loaded once per process and `file`: the first call loads `file` (found by
/// [`library_path`]) with `load`, later calls return the same table.
pub fn load_once<T: Send + Sync + 'static>(
    file: &str,
    load: impl FnOnce(Library) -> T,
) -> &'static T {
    use std::any::Any;
    use std::sync::Mutex;
    type Loaded = Vec<(String, &'static (dyn Any + Send + Sync))>;
    static LOADED: Mutex<Loaded> = Mutex::new(Vec::new());
    let mut loaded = LOADED.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(t) = loaded
        .iter()
        .filter(|(f, _)| f == file)
        .find_map(|(_, t)| t.downcast_ref::<T>())
    {
        return t;
    }
    let table: &'static T = Box::leak(Box::new(load(Library::open(&library_path(file)))));
    loaded.push((file.to_owned(), table));
    table
}
