//! What is derived from a scene for display: readouts, teaching views,
//! queries.

pub mod query;
pub mod readouts;
pub mod teaching;
