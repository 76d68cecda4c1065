//! Python bindings of leapo.
