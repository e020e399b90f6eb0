//! XML read as a whole document: the readers of `.ssd`, `.ssv` and
//! `modelDescription.xml` take their events from [`Document`], which
//! refuses, with the line, a document that is not well-formed, ends inside
//! an element (a truncated file), has no root element or has content after
//! it. A reader that stopped at the end of the text would otherwise take a
//! truncated system as a smaller one.

use quick_xml::events::Event;
use quick_xml::Reader;

use crate::files::text::quoted;

/// The events of one XML document, checked as a whole.
pub struct Document<'a> {
    text: &'a str,
    reader: Reader<&'a [u8]>,
    /// What the document is, for messages (`"the .ssd"`).
    what: &'static str,
    /// Open elements: name and the byte offset of their start tag.
    open: Vec<(String, u64)>,
    /// Whether the root element has been closed.
    closed: bool,
}

impl<'a> Document<'a> {
    /// Reads `text`, described as `what` in messages.
    pub fn new(text: &'a str, what: &'static str) -> Document<'a> {
        let mut reader = Reader::from_str(text);
        reader.config_mut().check_end_names = true;
        Document {
            text,
            reader,
            what,
            open: Vec::new(),
            closed: false,
        }
    }

    /// The 1-based line of byte `offset`.
    fn line(&self, offset: u64) -> usize {
        let end = usize::try_from(offset)
            .unwrap_or(usize::MAX)
            .min(self.text.len());
        1 + self.text.as_bytes()[..end]
            .iter()
            .filter(|b| **b == b'\n')
            .count()
    }

    /// The next event; [`Event::Eof`] only after the root element closed.
    pub fn next_event(&mut self) -> Result<Event<'a>, String> {
        let start = self.reader.buffer_position();
        let event = self.reader.read_event().map_err(|e| {
            format!(
                "line {}: {} is not well-formed XML: {e}",
                self.line(self.reader.error_position()),
                self.what
            )
        })?;
        match &event {
            Event::Start(e) | Event::Empty(e) => {
                if self.closed {
                    return Err(format!(
                        "line {}: {} has content after its root element",
                        self.line(start),
                        self.what
                    ));
                }
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                if matches!(event, Event::Start(_)) {
                    self.open.push((name, start));
                } else if self.open.is_empty() {
                    self.closed = true;
                }
            }
            Event::End(_) => {
                self.open.pop();
                self.closed = self.open.is_empty();
            }
            Event::Text(t)
                if self.open.is_empty() && t.iter().any(|b| !b.is_ascii_whitespace()) =>
            {
                return Err(format!(
                    "line {}: {} has text outside its root element",
                    self.line(start),
                    self.what
                ));
            }
            Event::Eof => {
                if let Some((name, offset)) = self.open.last() {
                    return Err(format!(
                        "line {}: {} ends inside the element {} opened on line {}: it is \
                         truncated or unbalanced",
                        self.line(self.reader.buffer_position()),
                        self.what,
                        quoted(name),
                        self.line(*offset)
                    ));
                }
                if !self.closed {
                    return Err(format!("{} has no root element", self.what));
                }
            }
            _ => {}
        }
        Ok(event)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_all(text: &str) -> Result<usize, String> {
        let mut doc = Document::new(text, "the .ssd");
        let mut n = 0;
        loop {
            if matches!(doc.next_event()?, Event::Eof) {
                return Ok(n);
            }
            n += 1;
        }
    }

    #[test]
    fn whole_documents_pass_and_truncated_ones_name_their_line() {
        let full = "<?xml version=\"1.0\"?>\n<a>\n <b x=\"1\"/>\n <c>\n  <d/>\n </c>\n</a>\n";
        assert!(read_all(full).is_ok());
        let cut = &full[..full.find("<d/>").unwrap() + 4];
        let err = read_all(cut).unwrap_err();
        assert!(
            err.contains("ends inside the element 'c' opened on line 4"),
            "{err}"
        );
        let err = read_all("<a><b></a>").unwrap_err();
        assert!(
            err.contains("line 1: the .ssd is not well-formed XML"),
            "{err}"
        );
        assert!(read_all("<a/><b/>")
            .unwrap_err()
            .contains("content after its root"));
        assert!(read_all("  ").unwrap_err().contains("has no root element"));
        assert!(read_all("<a/>junk").unwrap_err().contains("text outside"));
    }
}
