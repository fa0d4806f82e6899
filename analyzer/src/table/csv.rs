//! CSV (RFC 4180) for [`Table`]s: the writer, and the reader for what the writer wrote (the
//! sweep's merge reads shard tables back). Formatting rules: the [parent module](super).

use super::{Column, ColumnType, Table, TableError, Values};

/// Whether a string must be quoted: empty (so it differs from null), or holding the
/// separator, a quote or a line break.
fn needs_quotes(s: &str) -> bool {
    s.is_empty() || s.bytes().any(|b| matches!(b, b',' | b'"' | b'\n' | b'\r'))
}

fn push_str_field(out: &mut String, s: &str) {
    if needs_quotes(s) {
        out.push('"');
        out.push_str(&s.replace('"', "\"\""));
        out.push('"');
    } else {
        out.push_str(s);
    }
}

/// The table as CSV text: a header line, then one line per row, each ended by `\n`.
#[must_use]
pub fn to_csv(table: &Table) -> String {
    let mut out = String::new();
    for (j, c) in table.columns().iter().enumerate() {
        if j > 0 {
            out.push(',');
        }
        push_str_field(&mut out, &c.name);
    }
    out.push('\n');
    for i in 0..table.rows() {
        for (j, c) in table.columns().iter().enumerate() {
            if j > 0 {
                out.push(',');
            }
            match (&c.values, c.values.text(i)) {
                (_, None) => {}
                (Values::Str(_), Some(s)) => push_str_field(&mut out, &s),
                (_, Some(s)) => out.push_str(&s),
            }
        }
        out.push('\n');
    }
    out
}

/// One field of a CSV record: its text (quotes removed) and whether it was quoted.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Field {
    /// The text.
    pub text: String,
    /// Whether it was in quotes (an unquoted empty field is a null).
    pub quoted: bool,
}

/// Splits CSV text into records (RFC 4180: quoted fields may hold separators, doubled
/// quotes and line breaks; lines end with LF or CRLF). Returns each record with its first
/// line number.
///
/// # Errors
/// A quote inside an unquoted field, text after a closing quote, an unterminated quote.
pub fn records(text: &str) -> Result<Vec<(usize, Vec<Field>)>, TableError> {
    let mut out = Vec::new();
    let mut line = 1;
    let mut chars = text.chars().peekable();
    while chars.peek().is_some() {
        let first_line = line;
        let mut record = Vec::new();
        loop {
            let mut field = Field { text: String::new(), quoted: false };
            if chars.peek() == Some(&'"') {
                chars.next();
                field.quoted = true;
                loop {
                    match chars.next() {
                        None => {
                            return Err(TableError::Read {
                                line: first_line,
                                what: "unterminated quoted field".into(),
                            });
                        }
                        Some('"') if chars.peek() == Some(&'"') => {
                            chars.next();
                            field.text.push('"');
                        }
                        Some('"') => break,
                        Some(c) => {
                            if c == '\n' {
                                line += 1;
                            }
                            field.text.push(c);
                        }
                    }
                }
            } else {
                while let Some(&c) = chars.peek() {
                    if matches!(c, ',' | '\n' | '\r') {
                        break;
                    }
                    if c == '"' {
                        return Err(TableError::Read {
                            line,
                            what: "a quote inside an unquoted field".into(),
                        });
                    }
                    field.text.push(c);
                    chars.next();
                }
            }
            record.push(field);
            match chars.next() {
                Some(',') => continue,
                None | Some('\n') => break,
                Some('\r') if chars.peek() == Some(&'\n') => {
                    chars.next();
                    break;
                }
                Some(c) => {
                    return Err(TableError::Read {
                        line,
                        what: format!("unexpected {c:?} after a field"),
                    });
                }
            }
        }
        line += 1;
        // A blank line (a single empty unquoted field) is no record.
        if !(record.len() == 1 && record[0].text.is_empty() && !record[0].quoted) {
            out.push((first_line, record));
        }
    }
    Ok(out)
}

/// Reads a CSV text written by [`to_csv`] back into a table; `schema` gives each column's
/// type and nullability by its header name. An unquoted empty field is null; numbers are
/// parsed from their text (floats exactly: the writer's text round-trips).
///
/// # Errors
/// Malformed CSV, a row with the wrong number of fields, a value that does not parse as
/// its column's type, a null in a required column.
pub fn from_csv(
    text: &str,
    schema: &dyn Fn(&str) -> (ColumnType, bool),
) -> Result<Table, TableError> {
    let mut recs = records(text)?.into_iter();
    let Some((_, header)) = recs.next() else {
        return Err(TableError::Read { line: 1, what: "no header".into() });
    };
    let mut columns: Vec<Column> = header
        .iter()
        .map(|h| {
            let (ty, nullable) = schema(&h.text);
            let values = match ty {
                ColumnType::F64 => Values::F64(Vec::new()),
                ColumnType::U64 => Values::U64(Vec::new()),
                ColumnType::I64 => Values::I64(Vec::new()),
                ColumnType::Str => Values::Str(Vec::new()),
                ColumnType::Bool => Values::Bool(Vec::new()),
            };
            Column { name: h.text.clone(), nullable, values }
        })
        .collect();
    for (line, rec) in recs {
        if rec.len() != columns.len() {
            return Err(TableError::Read {
                line,
                what: format!("{} fields, the header has {}", rec.len(), columns.len()),
            });
        }
        for (c, f) in columns.iter_mut().zip(rec) {
            let null = f.text.is_empty() && !f.quoted;
            let bad = |ty: &str| TableError::Read {
                line,
                what: format!("column {}: {:?} is not {ty}", c.name, f.text),
            };
            match &mut c.values {
                Values::Str(v) => v.push((!null).then(|| f.text.clone())),
                Values::F64(v) => {
                    v.push(if null {
                        None
                    } else {
                        Some(f.text.parse().map_err(|_| bad("a number"))?)
                    });
                }
                Values::U64(v) => v.push(if null {
                    None
                } else {
                    Some(f.text.parse().map_err(|_| bad("an unsigned integer"))?)
                }),
                Values::I64(v) => v.push(if null {
                    None
                } else {
                    Some(f.text.parse().map_err(|_| bad("an integer"))?)
                }),
                Values::Bool(v) => v.push(match (null, f.text.as_str()) {
                    (true, _) => None,
                    (false, "true") => Some(true),
                    (false, "false") => Some(false),
                    _ => return Err(bad("true or false")),
                }),
            }
        }
    }
    Table::new(columns)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Table {
        Table::new(vec![
            Column::required("run", vec![0u64, 1, 2]),
            Column::required("s", vec!["ok".to_owned(), String::new(), "a,\"b\"\nc".to_owned()]),
            Column::optional("t", vec![Some("x".to_owned()), None, Some(String::new())]),
            Column::optional("x", vec![Some(1.0), None, Some(0.1 + 0.2)]),
            Column::optional("i", vec![Some(-3i64), Some(i64::MIN), None]),
            Column::optional("b", vec![None, Some(true), Some(false)]),
            Column::optional("u", vec![Some(u64::MAX), None, Some(0)]),
        ])
        .unwrap()
    }

    fn schema(name: &str) -> (ColumnType, bool) {
        match name {
            "run" => (ColumnType::U64, false),
            "s" => (ColumnType::Str, false),
            "t" => (ColumnType::Str, true),
            "x" => (ColumnType::F64, true),
            "i" => (ColumnType::I64, true),
            "b" => (ColumnType::Bool, true),
            _ => (ColumnType::U64, true),
        }
    }

    #[test]
    fn known_text() {
        assert_eq!(
            to_csv(&sample()),
            "run,s,t,x,i,b,u\n\
             0,ok,x,1.0,-3,,18446744073709551615\n\
             1,\"\",,,-9223372036854775808,true,\n\
             2,\"a,\"\"b\"\"\nc\",\"\",0.30000000000000004,,false,0\n"
        );
        let empty = Table::new(vec![Column::required("a b", Vec::<f64>::new())]).unwrap();
        assert_eq!(to_csv(&empty), "a b\n");
    }

    #[test]
    fn round_trip() {
        let t = sample();
        let text = to_csv(&t);
        let back = from_csv(&text, &schema).unwrap();
        assert_eq!(back, t);
        assert_eq!(to_csv(&back), text);
        // CRLF line ends read the same; a line break inside quotes is kept; blank lines
        // are no rows.
        let crlf = "run,s\r\n7,\"x\r\ny\"\r\n\r\n8,z";
        let t = from_csv(crlf, &schema).unwrap();
        assert_eq!(t.strings("s").unwrap(), [Some("x\r\ny".to_owned()), Some("z".to_owned())]);
        assert_eq!(t.strings("run").unwrap(), [Some("7".to_owned()), Some("8".to_owned())]);
    }

    #[test]
    fn malformed_text_is_an_error_with_its_line() {
        for (text, line, what) in [
            ("a,b\n1,\"2\n", 2, "unterminated"),
            ("a,b\n1,2\"\n", 2, "quote inside"),
            ("a,b\n1,\"2\"x\n", 2, "after a field"),
            ("run,s\n1\n", 2, "1 fields"),
            ("run,s\n1,a\nx,b\n", 3, "not an unsigned"),
            ("run,s\n1,\n", 2, "required"),
        ] {
            let e = from_csv(text, &schema).unwrap_err();
            let msg = e.to_string();
            assert!(msg.contains(what), "{text:?}: {msg}");
            if let TableError::Read { line: l, .. } = e {
                assert_eq!(l, line, "{text:?}");
            }
        }
    }
}
