#pragma once
// hri --behaviours FILE: the behaviour presets from a user's file (the format of
// share/hri-motion/behaviours.toml) instead of the built-in ones, for every subcommand.

namespace hri::app {

// Takes "--behaviours FILE" or "--behaviours=FILE" out of argv[1..argc) (before or after the
// subcommand) and makes FILE's presets the active ones. Returns 0, or kExitBadInput after a
// message naming the file and the key that was wrong.
int applyBehavioursOption(int& argc, char** argv);

}  // namespace hri::app
