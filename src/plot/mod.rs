//! Plots (behind the `plots` feature): the extended gait graph of paper Fig. 2.

pub mod gait_graph;

pub use gait_graph::{render_gait_graph, GaitGraphStyle, PlotError};
