//! Road profiles in distance (ISO 8608).
