//! The peer solvers' points (diffsol, scipy; `benches/peers/`, `docs/benchmarks.md` "Peers"),
//! read from their CSVs (schema [`crate::wp_csv`]) so that they go on the work-precision
//! figures and into the tables of this harness without re-measuring anything.
//!
//! A row is a peer's when its `method` is a peer's own label: `diffsol-<method>` or
//! `scipy-<method>` ([`PEER_PREFIXES`]). The diffsol runs also time our own BDF in the same
//! process (rows labelled `bdf`) for a like-for-like ratio; those rows are kept apart
//! ([`PeerPoints::own`]), not counted as peers.

use crate::wp_csv::{parse_csv, ParseError, WpRecord};
use std::path::{Path, PathBuf};

/// The prefixes of the peers' method labels.
pub const PEER_PREFIXES: [&str; 2] = ["diffsol-", "scipy-"];

/// Whether `method` is a peer's label (`diffsol-bdf`, `scipy-lsoda`, …).
pub fn is_peer(method: &str) -> bool {
    PEER_PREFIXES.iter().any(|p| method.starts_with(p))
}

/// The rows of the peers' CSVs, split by who was measured.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PeerPoints {
    /// The peers' own rows.
    pub peers: Vec<WpRecord>,
    /// Our integrators timed in the peer runs' process.
    pub own: Vec<WpRecord>,
}

/// The rows of one CSV text, split.
pub fn from_csv(text: &str) -> Result<PeerPoints, ParseError> {
    let (peers, own) = parse_csv(text)?
        .into_iter()
        .partition(|r| is_peer(&r.method));
    Ok(PeerPoints { peers, own })
}

/// Reading the peers' directory failed.
#[derive(Debug, thiserror::Error)]
pub enum PeersError {
    /// A file could not be read.
    #[error("peer results {path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A file is not a work-precision CSV.
    #[error("peer results {path}: {source}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: ParseError,
    },
}

/// The rows of every `peer_*.csv` in `dir`, files in name order.
pub fn read_dir(dir: &Path) -> Result<PeerPoints, PeersError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| PeersError::Io { path, source }
    };
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(io(dir))?
        .map(|e| e.map(|e| e.path()))
        .collect::<Result<_, _>>()
        .map_err(io(dir))?;
    files.retain(|p| {
        p.file_name()
            .and_then(|n| n.to_str())
            .is_some_and(|n| n.starts_with("peer_") && n.ends_with(".csv"))
    });
    files.sort();
    let mut out = PeerPoints::default();
    for path in files {
        let text = std::fs::read_to_string(&path).map_err(io(&path))?;
        let more = from_csv(&text).map_err(|source| PeersError::Parse { path, source })?;
        out.peers.extend(more.peers);
        out.own.extend(more.own);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wp_csv::HEADER;

    #[test]
    fn peer_rows_and_our_rows_are_told_apart() {
        let text = format!(
            "{HEADER}\n\
             figure2,bdf,finite-volume,400,1e-6,1e-8,2.1e-7,4.2e-7,2.4e-1,5,1122,1995,27,73\n\
             figure2,diffsol-bdf,finite-volume,400,1e-6,1e-8,2.6e-7,7.8e-7,1.8e-1,5,869,1917,17,85\n\
             figure2,scipy-lsoda,chebyshev,300,1e-8,1e-10,8.6e-10,1e-9,4.57,5,3506,5001,481,481\n"
        );
        let split = from_csv(&text).unwrap();
        let methods = |rows: &[WpRecord]| rows.iter().map(|r| r.method.clone()).collect::<Vec<_>>();
        assert_eq!(methods(&split.peers), vec!["diffsol-bdf", "scipy-lsoda"]);
        assert_eq!(methods(&split.own), vec!["bdf"]);
    }
}
