//! Tests of reading `frame ped_id x y` files: formats accepted, errors naming file, line, column.

use leapo_sim::track_file::{TrackFileError, parse_rows, read_rows};

use crate::tracks::temp_file;

fn error(text: &str) -> TrackFileError {
    parse_rows("scene.txt", text).unwrap_err()
}

#[test]
fn plain_and_scientific_notation_tabs_or_spaces_blank_lines_skipped() {
    let rows = parse_rows(
        "f",
        "0\t1.0\t1.41\t-5.68\n\n1.0000000e+01 1.0000000e+00   8.4568443e+00 -2.5e-1\n",
    )
    .unwrap();
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[1].line, 3);
    assert_eq!((rows[1].frame, rows[1].id), (10.0, 1.0));
    assert!((rows[1].x - 8.4568443).abs() < 1e-12 && rows[1].y == -0.25);
}

#[test]
fn missing_or_extra_columns_name_file_and_line() {
    let e = error("0 1 2 3\n10 1 2\n");
    assert!(
        matches!(e, TrackFileError::Malformed { line: 2, .. }),
        "{e:?}"
    );
    assert!(e.to_string().starts_with("scene.txt:2:"), "{e}");
    assert!(e.to_string().contains("found 3"), "{e}");
    let e = error("0 1 2 3 4\n");
    assert!(e.to_string().starts_with("scene.txt:1:"), "{e}");
}

#[test]
fn text_and_non_finite_values_name_file_line_and_column() {
    let e = error("0 1 2 3\n10 1 2 3\n20 1 abc 3\n");
    assert!(e.to_string().starts_with("scene.txt:3:"), "{e}");
    assert!(
        e.to_string().contains("column 3 (x)") && e.to_string().contains("abc"),
        "{e}"
    );
    let e = error("0 1 nan 3\n");
    assert!(e.to_string().contains("not finite"), "{e}");
    let e = error("frame ped_id x y\n");
    assert!(
        e.to_string().starts_with("scene.txt:1: column 1 (frame)"),
        "{e}"
    );
}

#[test]
fn reading_a_file_names_it() {
    let path = temp_file("bad_read.txt", "0 1 2 3\n1 x\n");
    let e = read_rows(&path).unwrap_err().to_string();
    assert!(e.starts_with(&format!("{}:2:", path.display())), "{e}");
    let missing = path.with_file_name("does_not_exist.txt");
    assert!(matches!(
        read_rows(&missing),
        Err(TrackFileError::Io { .. })
    ));
}
