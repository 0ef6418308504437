//! Names that pick one of a fixed list (surfaces, force directions, file
//! formats, figures): the one error every shell shows when a name is not
//! on its list, with the list; and numbers as those words show them.

/// A name that is none of the choices, said the same way everywhere:
/// `unknown surface "teapot"; choose one of plane, dome, …`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} \"{name}\"; choose one of {}", choices.join(", "))]
pub struct UnknownName {
    /// What kind of thing was named: "surface", "force direction", ….
    pub what: &'static str,
    /// The name given (clipped to 40 characters: it may come from a link).
    pub name: String,
    /// The names that would have been understood.
    pub choices: Vec<&'static str>,
}

impl UnknownName {
    /// The error for `name`, not one of `choices`.
    pub fn new(
        what: &'static str,
        name: &str,
        choices: impl IntoIterator<Item = &'static str>,
    ) -> Self {
        let mut clipped: String = name.chars().take(40).collect();
        if name.chars().count() > 40 {
            clipped.push('…');
        }
        UnknownName {
            what,
            name: clipped,
            choices: choices.into_iter().collect(),
        }
    }
}

/// Finds the item of `all` whose `name` is `name`, or says which names there are.
pub fn lookup<T: Copy>(
    what: &'static str,
    name: &str,
    all: &[T],
    name_of: impl Fn(T) -> &'static str,
) -> Result<T, UnknownName> {
    all.iter()
        .copied()
        .find(|&item| name_of(item) == name)
        .ok_or_else(|| UnknownName::new(what, name, all.iter().map(|&item| name_of(item))))
}

/// A number in at most 7 significant digits, without exponent or trailing zeros.
pub fn short_number(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    let digits = (6 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
    let text = format!("{v:.digits$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        &text
    };
    if text == "-0" {
        "0".into()
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unknown_name_lists_the_choices() {
        let err = lookup("colour", "mauve", &["red", "green"], |c| c).unwrap_err();
        assert_eq!(
            err.to_string(),
            "unknown colour \"mauve\"; choose one of red, green"
        );
        assert_eq!(
            lookup("colour", "green", &["red", "green"], |c| c),
            Ok("green")
        );
        let long = "x".repeat(100);
        assert!(UnknownName::new("colour", &long, []).name.chars().count() == 41);
    }
}
