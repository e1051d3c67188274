//! [`BodyArg`]: the value of `--body`, a clap value enum over tt-app's
//! [`BodyName`] whose possible values and their help are the registry's
//! names and summaries.

use clap::ValueEnum;
use clap::builder::PossibleValue;
use tt_app::registry::BodyName;

/// A built-in body as `--body` names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BodyArg(pub BodyName);

/// Every body, in the registry's order (that of help and error messages).
static ALL: [BodyArg; BodyName::ALL.len()] = {
    let mut all = [BodyArg(BodyName::TippeTop); BodyName::ALL.len()];
    let mut i = 0;
    while i < all.len() {
        all[i] = BodyArg(BodyName::ALL[i]);
        i += 1;
    }
    all
};

impl ValueEnum for BodyArg {
    fn value_variants<'a>() -> &'a [Self] {
        &ALL
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.0.name()).help(self.0.entry().summary))
    }
}

impl From<BodyArg> for BodyName {
    fn from(body: BodyArg) -> Self {
        body.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_help_are_the_registrys() {
        let variants: Vec<BodyName> = BodyArg::value_variants().iter().map(|b| b.0).collect();
        assert_eq!(variants, BodyName::ALL);
        for body in BodyName::ALL {
            let value = BodyArg(body).to_possible_value().expect("not hidden");
            assert_eq!(value.get_name(), body.name());
            assert_eq!(
                <BodyArg as ValueEnum>::from_str(body.name(), false),
                Ok(BodyArg(body))
            );
            // the summary of `tt bodies` is the help of `--body`
            assert_eq!(
                value.get_help().map(|h| h.to_string()).as_deref(),
                Some(body.entry().summary)
            );
        }
    }
}
