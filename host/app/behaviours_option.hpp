#pragma once
// hri --behaviours FILE <command> ...: the behaviour presets from a user's file (the format of
// share/hri-motion/behaviours.toml) instead of the built-in ones, for every subcommand. A global
// flag, given before the command (`hri campaign --behaviours B1 B3` has its own flag of that name:
// the presets to run).

namespace hri::app {

// Takes "--behaviours FILE" or "--behaviours=FILE" from before the command out of argv and makes
// FILE's presets the active ones. Returns 0, or kExitBadInput after a message naming the file and
// the key that was wrong (or saying that the flag goes before the command).
int applyBehavioursOption(int& argc, char** argv);

}  // namespace hri::app
