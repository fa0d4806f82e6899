//! The uavtrack flight-log analyzer: reading any MCAP file in bounded memory ([`read`],
//! [`decode`], [`info`]) and PX4 ULog files ([`ulog`]: read, described, converted to MCAP), scoring tracking and servo runs from ground truth ([`analyze`],
//! [`mapping`]), its tables ([`table`]) and plots ([`plot`]).
//!
//! ROS 2 bags (CDR messages, `ros2msg` schemas) are decoded by [`ros2`]; [`dump`] gives
//! any log's messages as JSON.
//!
//! Architecture invariant: the analyzer knows the log format (`uavtrack-flightlog`, re-exported
//! as [`format`]) and MCAP, and nothing of FMI, the co-simulation master, the recorder or the
//! command line: scoring a log compiles no FMU importer. It never trusts a controller's claims
//! where truth allows recomputing them.

pub use uavtrack_flightlog as format;

pub mod analyze;
pub mod decode;
pub mod dump;
pub mod info;
pub mod mapping;
pub mod plot;
pub mod read;
pub mod ros2;
pub mod table;
pub mod ulog;
