//! Empty: this package only builds zenohd plugins (see Cargo.toml).
