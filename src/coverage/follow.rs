//! Terrain following (next step).
