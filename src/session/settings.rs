//! Any setting of [`controls::SETTINGS`] by its key: what the element's
//! attributes, the page's controls and the browser's `set(key, value)` go
//! through, so that none of them names a setting's rule.

use super::{Session, SessionError};
use crate::scene::controls::{self, PlatePart, Rule};

impl Session {
    /// Sets the setting `key` to `value` (in the words of its link key and
    /// attribute: a number, or one of its names). On failure nothing changes.
    pub fn set_setting(&mut self, key: &str, value: &str) -> Result<(), SessionError> {
        let setting = controls::setting(key)?;
        let value = setting.check(value)?;
        match setting.rule {
            Rule::Plate(part) => {
                let p = self.plate();
                let m = p.material;
                // `check` let only finite numbers through.
                let number = || value.parse::<f64>().unwrap_or_default();
                match part {
                    PlatePart::YoungsModulus => {
                        self.set_material(number(), m.poisson_ratio(), m.thickness())
                    }
                    PlatePart::PoissonRatio => {
                        self.set_material(m.youngs_modulus(), number(), m.thickness())
                    }
                    PlatePart::Thickness => {
                        self.set_material(m.youngs_modulus(), m.poisson_ratio(), number())
                    }
                    PlatePart::Force => self.set_force(number(), p.direction),
                    PlatePart::Direction => self.set_force(p.q, value.parse()?),
                }
            }
            Rule::Scene {
                apply, on_empty, ..
            } => {
                // `check` let an empty value through only where it means
                // something on this scene.
                let value = match on_empty {
                    Some(on_empty) if value.is_empty() => on_empty(&self.scene),
                    _ => value.into_owned(),
                };
                // The scene's rules run in `set_settings`; a refused
                // setting leaves the scene as it was.
                let mut settings = self.scene.settings();
                apply(&mut settings, &value)?;
                self.scene.set_settings(settings)?;
                self.region_changed();
                Ok(())
            }
        }
    }

    /// The setting `key`'s value now, as [`Session::set_setting`] takes it.
    pub fn setting(&self, key: &str) -> Result<String, SessionError> {
        let setting = controls::setting(key)?;
        let p = self.plate();
        Ok(match setting.rule {
            Rule::Plate(PlatePart::YoungsModulus) => p.material.youngs_modulus().to_string(),
            Rule::Plate(PlatePart::PoissonRatio) => p.material.poisson_ratio().to_string(),
            Rule::Plate(PlatePart::Thickness) => p.material.thickness().to_string(),
            Rule::Plate(PlatePart::Force) => p.q.to_string(),
            Rule::Plate(PlatePart::Direction) => p.direction.name().to_string(),
            Rule::Scene { current, .. } => current(&self.scene.settings()),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::surfaces::BuiltinSurface;
    use crate::session::Viewport;

    fn session() -> Session {
        Session::new(BuiltinSurface::Dome, Viewport::new(400.0, 300.0, 1.0))
    }

    #[test]
    fn every_setting_reads_back_what_was_set() {
        let mut s = session();
        for setting in controls::SETTINGS {
            assert_eq!(
                s.setting(setting.key).unwrap(),
                setting.default,
                "{}",
                setting.key
            );
        }
        for (key, value) in [
            ("E", "20000"),
            ("nu", "0.25"),
            ("h", "0.2"),
            ("q", "-50"),
            ("dir", "normal"),
            ("model", "size-aware"),
            ("map", "harmonic"),
            ("mirror", "y"),
            ("refine", "4000"),
        ] {
            s.set_setting(key, value).unwrap();
            assert_eq!(s.setting(key).unwrap(), value);
        }
        assert_eq!(s.plate().q, -50.0);
        assert_eq!(s.scene().material().youngs_modulus(), 20000.0);
        s.set_setting("mirror", "").unwrap();
        assert_eq!(s.setting("mirror").unwrap(), "x", "the dome's own plane");
        s.set_setting("mirror", "off").unwrap();
        assert_eq!(s.scene().mirror(), None);
    }

    #[test]
    fn a_refused_value_changes_nothing() {
        let mut s = session();
        let err = s.set_setting("nu", "1.2").unwrap_err();
        assert!(err.to_string().contains("Poisson"), "{err}");
        assert_eq!(s.setting("nu").unwrap(), "0.3");
        assert_eq!(
            s.set_setting("model", "real").unwrap_err().to_string(),
            "unknown model \"real\"; choose one of paper, size-aware, exact, large"
        );
        assert!(
            s.set_setting("support", "clamped")
                .unwrap_err()
                .to_string()
                .starts_with("unknown setting")
        );
        assert_eq!(s.setting("model").unwrap(), "paper");
    }
}
