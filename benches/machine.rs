//! Which machine the benches ran on: the CPU's model name and vendor as the operating system
//! reports them, the instruction-set features `std::arch` detects, and the backend rot's batch
//! kernels picked. Printed when the benches start and written to `<criterion dir>/machine.json`,
//! where `ratios.py` reads it for its table's header.

use std::path::PathBuf;

/// What the benches record about the machine.
pub struct Machine {
    /// The CPU's model name (`/proc/cpuinfo`'s `model name`, or `sysctl
    /// machdep.cpu.brand_string` on macOS).
    pub model: String,
    /// The CPU's vendor (`vendor_id` / `CPU implementer`, or `machdep.cpu.vendor`).
    pub vendor: String,
    /// The architecture (`std::env::consts::ARCH`) and the operating system.
    pub arch: &'static str,
    pub os: &'static str,
    /// Logical CPUs.
    pub cpus: usize,
    /// The detected features among those rot or glam can use.
    pub features: Vec<&'static str>,
    /// `rot_core::batch::Backend::best()`'s name.
    pub backend: &'static str,
}

impl Machine {
    /// This machine.
    pub fn detect() -> Machine {
        let (model, vendor) = cpu_names();
        Machine {
            model,
            vendor,
            arch: std::env::consts::ARCH,
            os: std::env::consts::OS,
            cpus: std::thread::available_parallelism().map_or(1, |n| n.get()),
            features: features(),
            backend: rot_core::batch::Backend::best().name(),
        }
    }

    /// One line for people.
    pub fn line(&self) -> String {
        format!(
            "{} ({}), {} {}, {} logical CPUs; features: {}; rot batch backend: {}",
            self.model,
            self.vendor,
            self.arch,
            self.os,
            self.cpus,
            self.features.join(" "),
            self.backend
        )
    }

    /// The JSON object `ratios.py` reads.
    pub fn json(&self) -> String {
        let feats: Vec<String> = self.features.iter().map(|f| quote(f)).collect();
        format!(
            "{{\n  \"model\": {},\n  \"vendor\": {},\n  \"arch\": {},\n  \"os\": {},\n  \
             \"cpus\": {},\n  \"features\": [{}],\n  \"backend\": {}\n}}\n",
            quote(&self.model),
            quote(&self.vendor),
            quote(self.arch),
            quote(self.os),
            self.cpus,
            feats.join(", "),
            quote(self.backend)
        )
    }

    /// Prints the line and writes `machine.json` beside criterion's results (a failure to write
    /// is reported, not fatal).
    pub fn record(&self) {
        eprintln!("machine: {}", self.line());
        let dir = criterion_dir();
        let path = dir.join("machine.json");
        let written =
            std::fs::create_dir_all(&dir).and_then(|_| std::fs::write(&path, self.json()));
        if let Err(e) = written {
            eprintln!("machine: could not write {}: {e}", path.display());
        }
    }
}

/// A JSON string literal.
fn quote(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Where criterion writes: `$CRITERION_HOME`, else `$CARGO_TARGET_DIR/criterion`, else
/// `criterion/` in the target directory that holds this executable (`target/release/deps/`).
fn criterion_dir() -> PathBuf {
    if let Some(home) = std::env::var_os("CRITERION_HOME") {
        return PathBuf::from(home);
    }
    if let Some(target) = std::env::var_os("CARGO_TARGET_DIR") {
        return PathBuf::from(target).join("criterion");
    }
    std::env::current_exe()
        .ok()
        .and_then(|exe| exe.ancestors().nth(3).map(|t| t.join("criterion")))
        .unwrap_or_else(|| PathBuf::from("target/criterion"))
}

/// The model name and vendor as the operating system reports them.
fn cpu_names() -> (String, String) {
    let unknown = || "unknown".to_string();
    if let Ok(info) = std::fs::read_to_string("/proc/cpuinfo") {
        let field = |keys: &[&str]| {
            info.lines().find_map(|l| {
                let (k, v) = l.split_once(':')?;
                keys.contains(&k.trim()).then(|| v.trim().to_string())
            })
        };
        // x86: `model name`, `vendor_id`; aarch64: `CPU implementer`, `CPU part` (and
        // sometimes `model name` or `Hardware`).
        let model = field(&["model name", "Hardware"])
            .or_else(|| field(&["CPU part"]).map(|p| format!("CPU part {p}")));
        let vendor = field(&["vendor_id"])
            .or_else(|| field(&["CPU implementer"]).map(|i| format!("CPU implementer {i}")));
        return (
            model.unwrap_or_else(unknown),
            vendor.unwrap_or_else(unknown),
        );
    }
    let sysctl = |name: &str| {
        std::process::Command::new("sysctl")
            .args(["-n", name])
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
            .filter(|s| !s.is_empty())
    };
    let model = sysctl("machdep.cpu.brand_string").unwrap_or_else(unknown);
    let vendor = sysctl("machdep.cpu.vendor").unwrap_or_else(|| {
        if model.starts_with("Apple") {
            "Apple".to_string()
        } else {
            unknown()
        }
    });
    (model, vendor)
}

/// The detected features, among those rot's backends or glam can use.
#[allow(unused_mut)]
fn features() -> Vec<&'static str> {
    let mut out = Vec::new();
    macro_rules! detect {
        ($mac:ident: $($f:tt),+) => {
            $(if std::arch::$mac!($f) { out.push($f); })+
        };
    }
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    detect!(is_x86_feature_detected: "sse2", "sse3", "ssse3", "sse4.1", "sse4.2", "avx", "avx2",
        "fma", "f16c", "avx512f", "avx512dq", "avx512bw", "avx512vl", "avx512vbmi");
    #[cfg(target_arch = "aarch64")]
    detect!(is_aarch64_feature_detected: "neon", "fp16", "fcma", "dotprod", "sve", "sve2");
    out
}
