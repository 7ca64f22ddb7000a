//! The renderer on a small synthetic figure: a log axis, a dashed labelled series, markers,
//! a table and measurements. Checks every file is written, the PNG has the canvas size the
//! layout defines, the SVG carries the text, and the CSV has one row per point.

use poro_figures::model::{Accent, Axis, Colour, LineStyle, Measurement, Panel, Series, Table};
use poro_figures::render::layout::{
    PANEL_HEIGHT, PANEL_WIDTH, ROW_HEIGHT, TABLE_MARGIN, TITLE_HEIGHT,
};
use poro_figures::{write_figure, Figure};

fn synthetic() -> Figure {
    let decay: Vec<(f64, f64)> = (0..=20)
        .map(|k| {
            let x = k as f64 / 20.0;
            (x, (-5.0 * x).exp())
        })
        .collect();
    let line: Vec<(f64, f64)> = (0..=10).map(|k| (k as f64, 2.0 * k as f64)).collect();
    Figure {
        name: "synthetic",
        title: "Synthetic test figure".into(),
        columns: 2,
        panels: vec![
            Panel {
                title: "(a) decay on a log axis".into(),
                x: Axis::linear("X"),
                y: Axis::log("Δφ/Δφ^M"),
                series: vec![
                    Series::line(decay.clone(), Colour::Shade(0.0)).labelled("loading"),
                    Series::line(
                        decay.iter().map(|&(x, y)| (x, 2.0 * y)).collect(),
                        Colour::Shade(1.0),
                    )
                    .styled(LineStyle::Dashed)
                    .labelled("unloading"),
                ],
            },
            Panel {
                title: "(b) markers".into(),
                x: Axis::linear("t/T").with_range(0.0, 5.0),
                y: Axis::linear("σ'"),
                series: vec![Series::line(line, Colour::Accent(Accent::Red))
                    .styled(LineStyle::None)
                    .with_markers()
                    .labelled("points")],
            },
            Panel {
                title: "(c)".into(),
                x: Axis::log("T"),
                y: Axis::linear("q"),
                series: vec![Series::line(vec![(0.01, 1.0), (1.0, 2.0)], Colour::Black)
                    .styled(LineStyle::Dotted)],
            },
        ],
        table: Some(Table {
            header: vec!["material".into(), "T_{pe} (s)".into()],
            rows: vec![vec!["brain, tissue".into(), "12".into()]],
        }),
        measurements: vec![Measurement {
            name: "lead".into(),
            value: 0.15,
            description: "phase lead, fraction of T".into(),
        }],
    }
}

fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR");
    let be = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap());
    (be(16), be(20))
}

#[test]
fn synthetic_figure_writes_png_svg_and_csvs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figs");
    let fig = synthetic();
    let files = write_figure(&fig, &out).unwrap();
    let names: Vec<String> = files
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        [
            "synthetic.png",
            "synthetic.svg",
            "synthetic.csv",
            "synthetic-table.csv",
            "synthetic-measurements.csv"
        ]
    );
    // Two columns, two rows of panels, the title band, and the table: header + 1 row.
    let (w, h) = png_size(&std::fs::read(out.join("synthetic.png")).unwrap());
    assert_eq!(w, 2 * PANEL_WIDTH);
    assert_eq!(
        h,
        TITLE_HEIGHT + 2 * PANEL_HEIGHT + 2 * ROW_HEIGHT + 2 * TABLE_MARGIN
    );

    let svg = std::fs::read_to_string(out.join("synthetic.svg")).unwrap();
    // Markup is drawn in pieces: "Δφ/Δφ^M" as "Δφ/Δφ" and a smaller, raised "M"; "T_{pe} (s)"
    // as "T", a smaller "pe" and " (s)"; "σ'" with a prime.
    for text in [
        "Synthetic test figure",
        "(a) decay on a log axis",
        "Δφ/Δφ",
        "M",
        "unloading",
        "brain, tissue",
        "pe",
        "σ′",
    ] {
        // The backend writes each text element's content on a line of its own.
        assert!(svg.contains(&format!(">\n{text}\n<")), "SVG lacks {text}");
    }
    assert!(!svg.contains("Δφ^M") && !svg.contains("T_{pe}"));
    // The dashed series is drawn as several separate dash paths.
    assert!(svg.matches("<polyline").count() > 30);

    let csv = std::fs::read_to_string(out.join("synthetic.csv")).unwrap();
    let points: usize = fig
        .panels
        .iter()
        .flat_map(|p| &p.series)
        .map(|s| s.points.len())
        .sum();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("panel,series,label,x,y"));
    assert_eq!(lines.count(), points);
    assert!(csv.contains("\n0,1,unloading,0.05,"));
    let table = std::fs::read_to_string(out.join("synthetic-table.csv")).unwrap();
    assert_eq!(table, "material,T_{pe} (s)\n\"brain, tissue\",12\n");
    let m = std::fs::read_to_string(out.join("synthetic-measurements.csv")).unwrap();
    assert_eq!(
        m,
        "name,value,description\nlead,0.15,\"phase lead, fraction of T\"\n"
    );
    // No temporaries are left behind.
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 5);
}

/// The density in pixels per metre of a PNG's pHYs chunk.
fn png_density(bytes: &[u8]) -> Option<u32> {
    let at = bytes.windows(4).position(|w| w == b"pHYs")?;
    Some(u32::from_be_bytes(
        bytes[at + 4..at + 8].try_into().unwrap(),
    ))
}

#[test]
fn a_png_at_200_dpi_doubles_every_length_and_records_its_density() {
    let fig = synthetic();
    let default = poro_figures::render::png(&fig).unwrap();
    let fine = poro_figures::render::png_at(&fig, 200).unwrap();
    let (w, h) = png_size(&default);
    assert_eq!(png_size(&fine), (2 * w, 2 * h));
    // 100 and 200 dots per inch are 3937 and 7874 per metre.
    assert_eq!(png_density(&default), Some(3937));
    assert_eq!(png_density(&fine), Some(7874));
    match poro_figures::render::png_at(&fig, 20) {
        Err(e @ poro_figures::FigureError::Dpi { value: 20, .. }) => {
            assert!(e.to_string().contains("dpi = 20"), "{e}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_canvas_drawn_in_bands_is_the_canvas_drawn_at_once() {
    use poro_figures::render::{draw_in_bands, layout, table};
    let fig = synthetic();
    let k = 3.0;
    let table_width = table::table_width(fig.table.as_ref().unwrap(), k).unwrap();
    let big = layout::canvas_size_scaled(&fig, table_width, k);
    let whole = draw_in_bands(&fig, k, big, 3, big.1).unwrap();
    // Bands of 37 output rows (111 canvas rows) cut through panels, text and the table.
    let banded = draw_in_bands(&fig, k, big, 3, 37).unwrap();
    assert_eq!(whole.len(), banded.len());
    let differing = whole.iter().zip(&banded).filter(|(a, b)| a != b).count();
    let largest = whole
        .iter()
        .zip(&banded)
        .map(|(a, b)| a.abs_diff(*b))
        .max()
        .unwrap();
    // The shared line rasteriser clips a thick segment to the backend it draws on, so a curve
    // crossing a band edge is rounded differently there, by part of a pixel: few bytes differ
    // (0.08 %, by at most 13 of 255 after averaging).
    assert!(
        differing * 500 < whole.len() && largest <= 32,
        "{differing} of {} bytes differ (largest by {largest})",
        whole.len()
    );
    // Not a blank canvas: dark ink on at least 0.5 % of the pixels (about 1 %).
    let ink = whole
        .chunks(3)
        .filter(|p| p.iter().any(|&c| c < 128))
        .count();
    assert!(ink * 200 > whole.len() / 3, "{ink}");
}

#[test]
fn a_measurement_is_found_by_name_and_an_unknown_name_is_a_typed_error() {
    let fig = synthetic();
    assert_eq!(fig.measurement("lead").unwrap(), 0.15);
    match fig.measurement("leed") {
        Err(poro_figures::FigureError::UnknownMeasurement { figure, name }) => {
            assert_eq!((figure, name.as_str()), ("synthetic", "leed"));
        }
        other => panic!("{other:?}"),
    }
}
