#pragma once
// The --quality option of qmcrad-preprocess and qmcrad-render: the library's levels
// (qmcrad/solver/quality.hpp), their names and descriptions; an option given explicitly
// overrides its level's value (each tool's rules).

#include <string>

#include <CLI/CLI.hpp>

#include "qmcrad/solver/catalogue.hpp"
#include "qmcrad/solver/quality.hpp"

namespace qmcrad::apps {

inline CLI::Option* add_quality_option(CLI::App& app, std::string& level) {
  return app
      .add_option("--quality", level,
                  "Sets the paths (qmcrad-preprocess) or the eye rays, adaptive target, gather rays and light samples "
                  "(qmcrad-render) together, each to be overridden by its own option (docs/RESULTS.md: what each "
                  "reaches): " +
                      solver::catalogue_help(solver::quality_catalogue()))
      ->check(CLI::IsMember(solver::quality_names()));
}

}  // namespace qmcrad::apps
