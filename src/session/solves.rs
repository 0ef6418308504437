//! A session's model, map and mirror by name, as a shell passes them (each
//! through [`Session::set_setting`]), and its solves as bytes: the jobs a
//! worker runs, and its answers and failures taken back.

use super::{Session, SessionError};
use crate::scene::Shading;

/// A solve for a worker: which region and part it is for, and its bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct JobBytes {
    /// The region's generation.
    pub generation: u64,
    /// The part.
    pub part: u32,
    /// The job, encoded.
    pub bytes: Vec<u8>,
}

impl Session {
    /// Runs solves at once (a native build with the solver) or hands them
    /// out as [`Session::jobs`] (the browser, whose worker runs them).
    pub fn set_solve_mode(&mut self, mode: crate::scene::SolveMode) {
        self.scene.set_solve_mode(mode);
    }

    /// Shows (and will apply) the model named `name`: "paper",
    /// "size-aware" or "exact".
    pub fn set_model(&mut self, name: &str) -> Result<(), SessionError> {
        self.set_setting("model", name)
    }

    /// Asks for the disk map named `name`: "radial", "harmonic" or "auto".
    /// A closed region closes again with it; on failure nothing changes.
    pub fn set_map(&mut self, name: &str) -> Result<(), SessionError> {
        self.set_setting("map", name)
    }

    /// Turns the mirror on across the plane named `axis` ("x", "y", "z",
    /// or "" for the surface's own default) or off (None).
    pub fn set_mirror(&mut self, axis: Option<&str>) -> Result<(), SessionError> {
        self.set_setting("mirror", axis.unwrap_or("off"))
    }

    /// Colours by "displacement", "difference" (from the exact plate) or
    /// "stress" (the bending stress); the two last solve what they need.
    pub fn set_shading(&mut self, name: &str) -> Result<(), SessionError> {
        let shading = Shading::from_name(name).ok_or_else(|| {
            crate::names::UnknownName::new("colour map", name, Shading::ALL.map(Shading::name))
        })?;
        self.scene.set_shading(shading)?;
        self.region_changed();
        Ok(())
    }

    /// The solves the region needs, each as the bytes a solver worker takes.
    pub fn jobs(&self) -> Vec<JobBytes> {
        self.scene
            .jobs()
            .iter()
            .map(|j| JobBytes {
                generation: j.generation,
                part: j.part,
                bytes: j.encode(),
            })
            .collect()
    }

    /// The solves the scene still needs, as (region generation, part):
    /// cheap, for a shell that asks after every edit whether the job it
    /// runs is still the one wanted; [`Session::job_bytes`] then builds the
    /// one it starts.
    pub fn job_keys(&self) -> Vec<(u64, u32)> {
        self.scene.job_keys()
    }

    /// The job for part `part` of region `generation` as bytes for a
    /// solver worker, if the scene still needs it.
    pub fn job_bytes(&self, generation: u64, part: u32) -> Option<Vec<u8>> {
        self.scene.job(generation, part).map(|j| j.encode())
    }

    /// Takes a solver worker's answer (its bytes); true if it was for the
    /// current region.
    pub fn finish_solve(&mut self, bytes: &[u8]) -> Result<bool, SessionError> {
        let solution = crate::solve::RegionSolution::decode(bytes)
            .map_err(|e| SessionError::Link(e.to_string()))?;
        let current = self.scene.finish(solution)?;
        if current {
            self.region_changed();
        }
        Ok(current)
    }

    /// Takes a solver worker's failure for region `generation`, part `part`.
    pub fn fail_solve(&mut self, generation: u64, part: u32, message: &str) -> bool {
        let current = self.scene.fail(crate::solve::SolveFailure {
            generation,
            part,
            message: message.to_string(),
        });
        if current {
            self.teaching = None;
        }
        current
    }

    /// Vertices of a chart region's solve mesh (the exact plate, the
    /// harmonic map), from the next solve: 64 to a million.
    pub fn set_solve_vertices(&mut self, vertices: u32) {
        self.scene.set_solve_vertices(vertices);
    }

    /// How small regions on a mesh are refined: "auto", "off" or a vertex
    /// count (from the next close).
    pub fn set_refine(&mut self, refine: &str) -> Result<(), SessionError> {
        self.scene.set_refine(refine.parse()?);
        Ok(())
    }
}
