//! How many samples a pixel gets: 4× multisampling, except where the
//! adapter runs on the CPU.
//!
//! On a software adapter (SwiftShader, llvmpipe, WARP, a browser's
//! fallback adapter) every sample is rasterised and shaded by the CPU:
//! measured in headless Chromium on SwiftShader, a seeded session of 1000
//! edits with a frame every ten took 33.1 s with 4× multisampling and
//! 16.4 s without. A visitor without a GPU (a virtual machine, a locked-down
//! school computer) gets twice the frame rate for slightly jagged edges;
//! `on` asks for the multisampling anyway, `off` leaves it out on a GPU too.

use crate::names::{UnknownName, lookup};

/// Whether frames are multisampled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Antialias {
    /// 4× where the adapter is a GPU, none on one that runs on the CPU.
    #[default]
    Auto,
    /// 4× wherever the adapter allows it.
    On,
    /// One sample a pixel.
    Off,
}

/// The samples a pixel gets with multisampling.
const MULTISAMPLED: u32 = 4;

impl Antialias {
    /// Every choice, in the order the docs list them.
    pub const ALL: [Antialias; 3] = [Antialias::Auto, Antialias::On, Antialias::Off];

    /// Its name: `auto`, `on` or `off`.
    pub fn name(self) -> &'static str {
        match self {
            Antialias::Auto => "auto",
            Antialias::On => "on",
            Antialias::Off => "off",
        }
    }

    /// The choice named `name`.
    pub fn parse(name: &str) -> Result<Self, UnknownName> {
        lookup("antialiasing", name, &Self::ALL, Self::name)
    }

    /// Samples a pixel on an adapter of `device_type` whose colour and
    /// depth targets allow `supported(n)` samples.
    pub fn samples(self, device_type: wgpu::DeviceType, supported: impl Fn(u32) -> bool) -> u32 {
        let wanted = match self {
            Antialias::On => true,
            Antialias::Off => false,
            Antialias::Auto => device_type != wgpu::DeviceType::Cpu,
        };
        if wanted && supported(MULTISAMPLED) {
            MULTISAMPLED
        } else {
            1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wgpu::DeviceType;

    #[test]
    fn four_samples_on_a_gpu_one_on_the_cpu_unless_asked() {
        let all = |_| true;
        for gpu in [
            DeviceType::DiscreteGpu,
            DeviceType::IntegratedGpu,
            DeviceType::VirtualGpu,
            DeviceType::Other,
        ] {
            assert_eq!(Antialias::Auto.samples(gpu, all), 4, "{gpu:?}");
            assert_eq!(Antialias::Off.samples(gpu, all), 1, "{gpu:?}");
        }
        assert_eq!(Antialias::Auto.samples(DeviceType::Cpu, all), 1);
        assert_eq!(Antialias::On.samples(DeviceType::Cpu, all), 4);
        // Asked for, but the targets allow one sample only.
        assert_eq!(
            Antialias::On.samples(DeviceType::DiscreteGpu, |n| n == 1),
            1
        );
    }

    #[test]
    fn names_round_trip_and_a_wrong_one_lists_the_choices() {
        for a in Antialias::ALL {
            assert_eq!(Antialias::parse(a.name()), Ok(a));
        }
        let error = Antialias::parse("4x").unwrap_err().to_string();
        assert_eq!(
            error,
            "unknown antialiasing \"4x\"; choose one of auto, on, off"
        );
    }
}
