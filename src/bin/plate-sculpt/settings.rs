//! The setting flags of `deform`, one per setting of the library's table
//! (`plate_sculpt::scene::controls::SETTINGS`) that names a flag: their
//! names, help and defaults come from it, so that the command line, the
//! links and the page cannot drift apart.

use clap::{Arg, ArgMatches, Args, Command, FromArgMatches};
use plate_sculpt::scene::controls::{Kind, SETTINGS, Setting};

/// The setting flags given, in the table's order, each value as given.
pub struct SettingArgs {
    /// Each given flag's setting and value.
    pub given: Vec<(&'static Setting, String)>,
}

/// A setting's help: its doc line, its values and its default.
pub fn help(setting: &Setting) -> String {
    let values = match setting.kind {
        Kind::Number { .. } => String::new(),
        Kind::Choice(names) => format!(" One of {}.", names.join(", ")),
        Kind::ChoiceOrCount(names, what) => {
            format!(" One of {}, or a number of {what}.", names.join(", "))
        }
    };
    format!("{}{values} Default {}.", setting.doc, setting.default)
}

impl FromArgMatches for SettingArgs {
    fn from_arg_matches(matches: &ArgMatches) -> Result<Self, clap::Error> {
        let given = SETTINGS
            .iter()
            .filter(|s| s.flag.is_some())
            .filter_map(|s| matches.get_one::<String>(s.key).map(|v| (s, v.clone())))
            .collect();
        Ok(SettingArgs { given })
    }

    fn update_from_arg_matches(&mut self, matches: &ArgMatches) -> Result<(), clap::Error> {
        *self = SettingArgs::from_arg_matches(matches)?;
        Ok(())
    }
}

impl Args for SettingArgs {
    fn augment_args(command: Command) -> Command {
        SETTINGS
            .iter()
            .filter_map(|s| s.flag.map(|flag| (s, flag)))
            .fold(command, |command, (setting, flag)| {
                command.arg(
                    Arg::new(setting.key)
                        .long(flag)
                        .value_name(match setting.kind {
                            Kind::Number { .. } => "NUMBER",
                            Kind::Choice(_) => "NAME",
                            Kind::ChoiceOrCount(..) => "NAME|N",
                        })
                        .help(help(setting))
                        .allow_hyphen_values(true),
                )
            })
    }

    fn augment_args_for_update(command: Command) -> Command {
        SettingArgs::augment_args(command)
    }
}
