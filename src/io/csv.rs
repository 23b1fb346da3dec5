//! A table as CSV (RFC 4180), for tools that do not read Parquet (a
//! spreadsheet, MATLAB's `readtable` before Parquet support): `pdlab show
//! FILE --csv`. Floats are written in Rust's shortest form that reads back
//! to the same bits, so a CSV round trip loses nothing; missing values are
//! empty fields; a text with a comma, a quote or a line break is quoted, its
//! quotes doubled. Parquet stays the published format.

use std::io::Write;

use polars::prelude::*;

/// Writes `df` as CSV to `out`: a header of the column names, then one
/// line per row, `\n`-terminated.
pub fn write_csv(df: &DataFrame, out: &mut impl Write) -> Result<(), Box<dyn std::error::Error + Send + Sync>> {
    let cols = df.get_columns();
    let header: Vec<String> = cols.iter().map(|c| field(c.name().as_str())).collect();
    writeln!(out, "{}", header.join(","))?;
    let text: Vec<Vec<String>> = cols.iter().map(column_text).collect::<Result<_, _>>()?;
    for i in 0..df.height() {
        let row: Vec<&str> = text.iter().map(|c| c[i].as_str()).collect();
        writeln!(out, "{}", row.join(","))?;
    }
    Ok(())
}

/// One column's fields: floats exactly, integers and booleans as written,
/// anything else as polars casts it to text; missing values empty.
fn column_text(c: &Column) -> PolarsResult<Vec<String>> {
    let s = c.as_materialized_series();
    Ok(match s.dtype() {
        DataType::Float64 => s.f64()?.into_iter().map(|v| v.map(float).unwrap_or_default()).collect(),
        DataType::Float32 => s.f32()?.into_iter().map(|v| v.map(|x| float(x as f64)).unwrap_or_default()).collect(),
        DataType::Boolean => s.bool()?.into_iter().map(|v| v.map(|b| b.to_string()).unwrap_or_default()).collect(),
        DataType::String => s.str()?.into_iter().map(|v| v.map(field).unwrap_or_default()).collect(),
        dt if dt.is_unsigned_integer() => s.cast(&DataType::UInt64)?.u64()?.into_iter().map(|v| v.map(|x| x.to_string()).unwrap_or_default()).collect(),
        dt if dt.is_integer() => s.cast(&DataType::Int64)?.i64()?.into_iter().map(|v| v.map(|x| x.to_string()).unwrap_or_default()).collect(),
        _ => s.cast(&DataType::String)?.str()?.into_iter().map(|v| v.map(field).unwrap_or_default()).collect(),
    })
}

/// A float in the shortest decimal that parses back to the same bits
/// (`NaN`, `inf`, `-inf` as Rust writes them).
fn float(x: f64) -> String {
    format!("{x:?}")
}

/// A text field, quoted where RFC 4180 needs it.
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) || s.starts_with(' ') || s.ends_with(' ') {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_are_quoted_where_needed_and_floats_read_back_exactly() {
        assert_eq!(field("box.lz=0.057,sdof.c=7.6"), "\"box.lz=0.057,sdof.c=7.6\"");
        assert_eq!(field("say \"hi\""), "\"say \"\"hi\"\"\"");
        assert_eq!(field("plain"), "plain");
        for x in [0.1, 1.0 / 3.0, 2.0e-300, 123456789.123, -0.0, 5e-324, f64::MAX] {
            assert_eq!(float(x).parse::<f64>().unwrap().to_bits(), x.to_bits(), "{x}");
        }
        assert_eq!(float(2.0), "2.0");
    }
}
