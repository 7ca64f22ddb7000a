//! `poro figure` at the command line: an unknown name is bad input (exit 2, nothing written),
//! and a figure that needs no model run (Table 1) writes its PNG, SVG and CSVs with the
//! published rows.

use std::process::Command;

fn poro() -> Command {
    Command::new(env!("CARGO_BIN_EXE_poro"))
}

#[test]
fn unknown_figure_is_bad_input_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figs");
    let output = poro()
        .args(["figure", "fig-99", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("unknown figure `fig-99`"), "{stderr}");
    assert!(
        stderr.contains("table-tpe"),
        "the allowed names are listed: {stderr}"
    );
    assert!(!out.exists());
}

#[test]
fn table_figure_writes_every_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figs");
    let output = poro()
        .args(["figure", "table-tpe", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(output.status.success(), "{output:?}");
    for file in ["table-tpe.png", "table-tpe.svg", "table-tpe-table.csv"] {
        let path = out.join(file);
        assert!(path.is_file(), "{} missing", path.display());
    }
    let png = std::fs::read(out.join("table-tpe.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    // Every tissue of the paper's Table 1 has its row.
    let table = std::fs::read_to_string(out.join("table-tpe-table.csv")).unwrap();
    for tissue in &poroelastic::dimensional::TABLE_1 {
        assert!(
            table.contains(tissue.name),
            "{} missing:\n{table}",
            tissue.name
        );
    }
    // No temporaries of the atomic writer are left behind.
    for entry in std::fs::read_dir(&out).unwrap() {
        let name = entry.unwrap().file_name();
        assert!(!name.to_string_lossy().starts_with('.'), "{name:?}");
    }
}

/// Width and height of a PNG from its IHDR chunk.
fn png_size(path: &std::path::Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    let be = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap());
    (be(16), be(20))
}

#[test]
fn dpi_scales_the_png_and_a_density_out_of_range_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let (default, fine) = (dir.path().join("100"), dir.path().join("300"));
    for (out, dpi) in [(&default, "100"), (&fine, "300")] {
        let output = poro()
            .args(["figure", "table-tpe", "--dpi", dpi, "--out"])
            .arg(out)
            .output()
            .unwrap();
        assert!(output.status.success(), "{output:?}");
    }
    // 300 dpi triples every length of the 100-dpi layout.
    let (w, h) = png_size(&default.join("table-tpe.png"));
    assert_eq!(png_size(&fine.join("table-tpe.png")), (3 * w, 3 * h));
    let out = dir.path().join("bad");
    let output = poro()
        .args(["figure", "table-tpe", "--dpi", "20", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("parameter `dpi` = 20 is out of range: allowed 50 to 1200"),
        "{stderr}"
    );
    assert!(!out.exists());
}
