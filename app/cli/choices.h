#pragma once
/// \file
/// Option words mapped to the core's enums: CLI11 turns the word on the command line into the
/// enum (`addChoice`), job files are read with `choiceOf`, and reports name a value with `nameOf`.
/// One table per option, so the three agree.

#include "core/base/errors.h"
#include "core/io/export_preset.h"
#include "core/mesh/transform_scene.h"

#include <CLI/CLI.hpp>

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace mien::cli {

template <class E>
using Choices = std::vector<std::pair<std::string, E>>;

/// "a, b or c": the words of a table, for messages.
template <class E>
std::string choiceWords(const Choices<E>& choices) {
  std::string words;
  for (std::size_t i = 0; i < choices.size(); ++i)
    words += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
  return words;
}

/// The value of `word`. \throws InvalidInput naming `what` and the words it takes
template <class E>
E choiceOf(const Choices<E>& choices, const std::string& word, const std::string& what) {
  for (const auto& [w, e] : choices)
    if (w == word) return e;
  throw InvalidInput(what + " takes " + choiceWords(choices) + ", not '" + word + "'");
}

/// An option of `command` whose word (one of `choices`, nothing else: not the enum's number) sets
/// `target`.
template <class E>
CLI::Option* addChoice(CLI::App* command, const std::string& name, E& target, const Choices<E>& choices,
                       const std::string& description) {
  std::vector<std::string> words;
  for (const auto& c : choices) words.push_back(c.first);
  std::string text;
  for (const auto& w : words) text += (text.empty() ? "" : "|") + w;
  return command
      ->add_option_function<std::string>(
          name, [&target, choices, name](const std::string& word) { target = choiceOf(choices, word, name); }, description)
      ->check(CLI::IsMember(words))
      ->option_text(text);
}

/// The words of a table, as a set.
template <class E>
std::set<std::string> wordsOf(const Choices<E>& choices) {
  std::set<std::string> words;
  for (const auto& c : choices) words.insert(c.first);
  return words;
}

/// The word of `value` (the first, when a table gives two words one value).
template <class E>
std::string nameOf(const Choices<E>& choices, E value) {
  for (const auto& [w, e] : choices)
    if (e == value) return w;
  return "?";
}

/// `--up` of the commands that take a head's up axis.
inline const Choices<UpAxis>& upAxisChoices() {
  static const Choices<UpAxis> c = {{"y", UpAxis::Y}, {"z", UpAxis::Z}};
  return c;
}

/// `--preset NAME` (names checked when parsing) and `--morph-normals` / `--no-morph-normals` of the
/// commands that write a scene file, into a PresetChoice's `name` and `morphNormals`.
template <class Choice>
void addPresetOption(CLI::App* command, Choice& preset) {
  std::vector<std::string> names;
  for (const ExportPreset& p : exportPresets()) names.push_back(p.name);
  command
      ->add_option("--preset", preset.name,
                   "write for a client: " + exportPresetNames() +
                       " (its format, units, axes, influences, names, shape normals, sparse and quantized data; "
                       "docs/formats.md, Presets)")
      ->check(CLI::IsMember(names));
  auto* on = command->add_flag_callback(
      "--morph-normals", [&preset] { preset.morphNormals = true; },
      "write each blend shape's normal offsets too, whatever the preset says");
  auto* off = command->add_flag_callback(
      "--no-morph-normals", [&preset] { preset.morphNormals = false; },
      "leave the blend shapes' normal offsets out, whatever the preset says");
  on->excludes(off);
}

}  // namespace mien::cli
