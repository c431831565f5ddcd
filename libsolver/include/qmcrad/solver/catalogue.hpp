#pragma once
// What every catalogue of choices answers (a walk's termination, a layout, the light choice,
// the pixel samples, the quality levels): an entry a choice, each with its command-line
// name and a one-line description (Info::name, Info::description; Info::kind where the
// choice is an enum). The tools and the Python module take their lists of choices, their
// help texts and their errors from here, so that a new choice is one entry.

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace qmcrad::solver {

/// The catalogue's names, in its order (a tool's list of choices).
template <class Info>
std::vector<std::string> catalogue_names(std::span<const Info> catalogue) {
  std::vector<std::string> out;
  for (const Info& i : catalogue) out.emplace_back(i.name);
  return out;
}

/// "a, b, c": the names for a message.
template <class Info>
std::string catalogue_list(std::span<const Info> catalogue) {
  std::string out;
  for (const Info& i : catalogue) out += (out.empty() ? "" : ", ") + std::string(i.name);
  return out;
}

/// "a (what a does), b (what b does)": the choices for a tool's help.
template <class Info>
std::string catalogue_help(std::span<const Info> catalogue) {
  std::string out;
  for (const Info& i : catalogue)
    out += (out.empty() ? "" : ", ") + std::string(i.name) + " (" + std::string(i.description) + ")";
  return out;
}

/// The entry of that name; throws std::invalid_argument naming the word and the known
/// names ("unknown <what> 'x' (known: a, b)").
template <class Info>
const Info& catalogue_entry(std::span<const Info> catalogue, std::string_view name, std::string_view what) {
  for (const Info& i : catalogue)
    if (i.name == name) return i;
  throw std::invalid_argument("unknown " + std::string(what) + " '" + std::string(name) +
                              "' (known: " + catalogue_list(catalogue) + ")");
}

/// The entry of that kind (a catalogue lists every kind; the first entry otherwise).
template <class Info, class Kind>
const Info& catalogue_entry_of(std::span<const Info> catalogue, Kind kind) {
  for (const Info& i : catalogue)
    if (i.kind == kind) return i;
  return catalogue.front();
}

}  // namespace qmcrad::solver
