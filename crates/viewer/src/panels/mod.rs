//! The viewer's panels, after egui's demo: each owns its state and draws itself; the app
//! (`app.rs`) owns the panels and lays them out.
//!
//! - `controls`: sampling and display settings;
//! - `growth`: Bridson's growth animated a few samples per frame;
//! - `relax`: the set relaxed on screen (Gaussian blue noise or Lloyd's), a few iterations a
//!   frame;
//! - `export`: screenshots, PNG and point files;
//! - `stats`: the statistics of the current set;
//! - `spectrum`: the periodogram and its radial profile, computed off the UI thread;
//! - `accuracy`: rho and time against k;
//! - `noise`: blue-noise masks, their patterns, spectrum and a dithered gradient;
//! - `stipple`: a photo stippled live, its tour and pen-up length, the page's SVG.
//! - `scatter`: several classes at once, a colour a class, and a density brush whose dabs
//!   change the set only around them.

pub mod accuracy;
pub mod controls;
pub mod export;
pub mod growth;
pub mod noise;
pub mod relax;
pub mod scatter;
pub mod spectrum;
pub mod stats;
pub mod stipple;
