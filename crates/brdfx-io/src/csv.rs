//! CSV records as RFC 4180 writes them, by the `csv` crate: fields separated by commas, a field
//! that holds a comma, a double quote, a carriage return or a line feed enclosed in double quotes
//! with each of its quotes doubled, every record ended by a line feed. The one CSV writer of
//! every crate, so that a text cell (a material's file name, a `--set` line, a curve's label)
//! can never shift the columns.

/// One record: the fields, quoted where RFC 4180 requires it, joined by commas, then a line feed.
pub fn record<S: AsRef<str>>(fields: impl IntoIterator<Item = S>) -> String {
    let mut writer = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .quote_style(csv::QuoteStyle::Necessary)
        .from_writer(Vec::new());
    writer
        .write_record(fields.into_iter().map(|f| f.as_ref().to_owned()))
        .expect("writing CSV into memory cannot fail");
    let bytes = writer
        .into_inner()
        .expect("flushing CSV into memory cannot fail");
    String::from_utf8(bytes).expect("the csv crate writes the UTF-8 it is given")
}

/// One field as [`record`] writes it (quoted where needed), without the line feed.
pub fn field(text: &str) -> String {
    let mut line = record([text]);
    line.pop();
    line
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_fields_are_written_as_they_are() {
        assert_eq!(record(["n", "0.5", "", "f416"]), "n,0.5,,f416\n");
        assert_eq!(field("x y;z"), "x y;z");
    }

    #[test]
    fn commas_quotes_and_line_breaks_are_quoted() {
        assert_eq!(field("a,b"), "\"a,b\"");
        assert_eq!(field("say \"hi\""), "\"say \"\"hi\"\"\"");
        assert_eq!(field("two\nlines"), "\"two\nlines\"");
        assert_eq!(field("cr\r"), "\"cr\r\"");
        assert_eq!(
            record(["gold, metallic.binary", "n=120 diffuse=0.1,0.1,0.1"]),
            "\"gold, metallic.binary\",\"n=120 diffuse=0.1,0.1,0.1\"\n"
        );
    }

    #[test]
    fn a_quoted_record_reads_back_to_its_fields() {
        let fields = ["gold, \"metallic\"", "two\nlines", "plain", ""];
        let line = record(fields);
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .from_reader(line.as_bytes());
        let read: Vec<String> = reader
            .records()
            .next()
            .unwrap()
            .unwrap()
            .iter()
            .map(str::to_owned)
            .collect();
        assert_eq!(read, fields);
    }
}
