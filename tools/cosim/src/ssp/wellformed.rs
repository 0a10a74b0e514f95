//! Well-formedness of a whole SSD / SSV document ([`check`]): quick-xml's serde layer only
//! unescapes what it reads, so an undefined entity in an attribute cosim ignores, or a broken
//! part it skips, would pass. Every element, attribute, reference and end tag is checked
//! here, and the error names the line and column.

use quick_xml::Reader;
use quick_xml::escape::EscapeError;
use quick_xml::events::{BytesRef, BytesStart, Event};

use super::SspError;

/// The 1-based line and column of byte `offset` of `xml`.
fn line_col(xml: &str, offset: usize) -> (usize, usize) {
    let mut end = offset.min(xml.len());
    while !xml.is_char_boundary(end) {
        end -= 1;
    }
    let before = &xml[..end];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

fn error_at(xml: &str, what: &str, offset: usize, message: impl std::fmt::Display) -> SspError {
    let (line, col) = line_col(xml, offset);
    SspError::Parse {
        what: what.into(),
        message: format!("not well-formed XML at line {line}, column {col}: {message}"),
    }
}

/// Refuse `xml` (the document `what`) unless it is well-formed XML: one root element, matching
/// end tags, well-formed attributes, only the predefined entities (`&amp;` `&lt;` `&gt;`
/// `&apos;` `&quot;`) and valid character references, in text and attribute values alike.
pub(crate) fn check(xml: &str, what: &str) -> Result<(), SspError> {
    let mut reader = Reader::from_str(xml);
    let (mut depth, mut roots) = (0usize, 0usize);
    loop {
        let start = reader.buffer_position() as usize;
        let event = reader
            .read_event()
            .map_err(|e| error_at(xml, what, reader.error_position() as usize, e))?;
        match event {
            Event::Start(e) | Event::Empty(e) if depth == 0 && roots > 0 => {
                let name = e.name().as_ref().to_string();
                return Err(error_at(
                    xml,
                    what,
                    start,
                    format!("a second root element <{name}>"),
                ));
            }
            Event::Start(e) => {
                attributes(xml, what, start, &e)?;
                roots += usize::from(depth == 0);
                depth += 1;
            }
            Event::Empty(e) => {
                attributes(xml, what, start, &e)?;
                roots += usize::from(depth == 0);
            }
            Event::End(_) => depth = depth.saturating_sub(1),
            Event::GeneralRef(r) => reference(xml, what, start, &r)?,
            Event::Text(t) if depth == 0 && !t.trim().is_empty() => {
                return Err(error_at(xml, what, start, "text outside the root element"));
            }
            Event::Eof if depth > 0 => {
                return Err(error_at(
                    xml,
                    what,
                    xml.len(),
                    "the document ends inside an element (a missing end tag)",
                ));
            }
            Event::Eof if roots == 0 => {
                return Err(error_at(xml, what, xml.len(), "no root element"));
            }
            Event::Eof => return Ok(()),
            _ => {}
        }
    }
}

/// A reference in text (`&name;` or `&#...;`), the event starting at byte `at`.
fn reference(xml: &str, what: &str, at: usize, r: &BytesRef) -> Result<(), SspError> {
    if r.is_char_ref() {
        return match r.resolve_char_ref() {
            Ok(Some(_)) => Ok(()),
            Ok(None) => Err(error_at(
                xml,
                what,
                at,
                "a character reference to no character",
            )),
            Err(e) => Err(error_at(xml, what, at, e)),
        };
    }
    let name = r.to_string();
    if ["amp", "lt", "gt", "apos", "quot"].contains(&name.as_str()) {
        Ok(())
    } else {
        Err(error_at(
            xml,
            what,
            at,
            format!("undefined entity '&{name};'"),
        ))
    }
}

/// The attributes of the element that starts at byte `at`: syntax, and every value unescaped.
fn attributes(xml: &str, what: &str, at: usize, e: &BytesStart) -> Result<(), SspError> {
    for a in e.attributes().with_checks(true) {
        let a = a.map_err(|err| error_at(xml, what, at, err))?;
        if let Err(err) = a.normalized_value(quick_xml::XmlVersion::Implicit1_0) {
            // The value is a slice of `xml` (a borrowing reader): its offset is exact.
            let base = (a.value.as_ptr() as usize).wrapping_sub(xml.as_ptr() as usize);
            let base = if base < xml.len() { base } else { at };
            let key = a.key.as_ref().to_string();
            let (offset, message) = match &err {
                quick_xml::Error::Escape(EscapeError::UnrecognizedEntity(range, name)) => (
                    base + range.start.saturating_sub(1),
                    format!("undefined entity '&{name};' in attribute '{key}'"),
                ),
                other => (base, format!("attribute '{key}': {other}")),
            };
            return Err(error_at(xml, what, offset, message));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::check;

    fn err(xml: &str) -> String {
        check(xml, "x.ssd").unwrap_err().to_string()
    }

    #[test]
    fn well_formed_documents_pass() {
        check(
            "<?xml version=\"1.0\"?>\n<a b=\"&amp;&#65;\"><c/>x &lt; y</a>\n",
            "x",
        )
        .unwrap();
    }

    #[test]
    fn an_undefined_entity_in_an_attribute_is_refused_with_line_and_column() {
        let e = err("<a>\n  <b c=\"x&bogus;\"/>\n</a>");
        assert!(
            e.contains("x.ssd") && e.contains("line 2, column 10") && e.contains("&bogus;"),
            "{e}"
        );
    }

    #[test]
    fn undefined_entities_in_text_mismatched_tags_and_two_roots_are_refused() {
        assert!(err("<a>&nope;</a>").contains("undefined entity '&nope;'"));
        assert!(err("<a><b></a>").contains("line 1"));
        assert!(err("<a/><b/>").contains("a second root element <b>"));
        assert!(err("<a>").contains("missing end tag"));
        assert!(err("").contains("no root element"));
    }
}
