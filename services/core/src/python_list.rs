//! Python list literals of strings (`['a', "it's"]`): HM-EQA's `questions.csv` writes its
//! choices this way and OpenEQA's judge prompt takes its extra answers this way, so reading and
//! writing them is done once here.

/// Parses a Python list of string literals (`['a', "b's"]`); the error says what is wrong.
pub fn parse(text: &str) -> Result<Vec<String>, String> {
    let inner = text
        .trim()
        .strip_prefix('[')
        .and_then(|t| t.strip_suffix(']'))
        .ok_or_else(|| format!("{text:?} is not a [...] list"))?;
    let mut items = Vec::new();
    let mut chars = inner.chars().peekable();
    loop {
        while chars.peek().is_some_and(|c| c.is_whitespace()) {
            chars.next();
        }
        let Some(quote) = chars.next() else { break };
        if quote != '\'' && quote != '"' {
            return Err(format!("expected a quoted string, found {quote:?}"));
        }
        let mut item = String::new();
        loop {
            match chars.next() {
                None => return Err("unterminated string".into()),
                Some('\\') => match chars.next() {
                    Some('n') => item.push('\n'),
                    Some('r') => item.push('\r'),
                    Some('t') => item.push('\t'),
                    Some(c) => item.push(c),
                    None => return Err("dangling backslash".into()),
                },
                Some(c) if c == quote => break,
                Some(c) => item.push(c),
            }
        }
        items.push(item);
        while chars.peek().is_some_and(|c| c.is_whitespace()) {
            chars.next();
        }
        match chars.next() {
            None => break,
            Some(',') => {}
            Some(c) => return Err(format!("expected ',' between items, found {c:?}")),
        }
    }
    Ok(items)
}

/// Python's `repr` of a list of strings: single quotes unless the item holds one and no
/// double quote, as Python chooses.
pub fn repr(items: &[String]) -> String {
    let quoted = |s: &String| {
        let quote = if s.contains('\'') && !s.contains('"') {
            '"'
        } else {
            '\''
        };
        let mut out = String::from(quote);
        for c in s.chars() {
            match c {
                '\\' => out.push_str("\\\\"),
                '\n' => out.push_str("\\n"),
                '\r' => out.push_str("\\r"),
                '\t' => out.push_str("\\t"),
                c if c == quote => {
                    out.push('\\');
                    out.push(c);
                }
                c => out.push(c),
            }
        }
        out.push(quote);
        out
    };
    format!(
        "[{}]",
        items.iter().map(quoted).collect::<Vec<_>>().join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn items(items: &[&str]) -> Vec<String> {
        items.iter().map(|s| (*s).to_owned()).collect()
    }

    #[test]
    fn lists_are_written_as_python_writes_them_and_read_back() {
        assert_eq!(repr(&[]), "[]");
        assert_eq!(repr(&items(&["a", "it's"])), "['a', \"it's\"]");
        assert_eq!(
            repr(&items(&["say \"hi\"", "x\\y"])),
            "['say \"hi\"', 'x\\\\y']"
        );
        assert_eq!(repr(&items(&["both ' and \""])), "['both \\' and \"']");
        for list in [
            items(&[]),
            items(&["a", "it's", "line\nbreak\r\ttab", "both ' and \"", "x\\y"]),
        ] {
            assert_eq!(parse(&repr(&list)).unwrap(), list);
        }
        assert_eq!(
            parse("['a', \"it's\", 'b\\'c']").unwrap(),
            ["a", "it's", "b'c"]
        );
        assert!(parse("'a'").is_err());
        assert!(parse("['a' 'b']").is_err());
        assert!(parse("['a").is_err());
    }
}
