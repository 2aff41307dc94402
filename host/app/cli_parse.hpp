#pragma once
// CLI11 glue shared by the subcommands: parse (every parse error is exit code 2), the NaN-proof
// range validators and the output path checks (common/include/hri/cli/).
#include "app/command.hpp"
#include "cli/output_paths.hpp"
#include "cli/parse_flags.hpp"
#include "cli/range_validator.hpp"

namespace hri::app {

using hri::cli::badOutputPath;
using hri::cli::checkOutputFile;
using hri::cli::checkOutputFolder;
using hri::cli::parseOrExit;
static_assert(hri::cli::kExitBadFlags == kExitBadInput);

}  // namespace hri::app
