#pragma once
// Small edits of edge labels that the generators (observer composition,
// synthesis) make to imported or generated models.

#include <string>

#include "gotiga/models/document.hpp"

namespace gotiga::models {

// guard := `conjunct && (guard)` (just `conjunct` if the guard was empty); marks it modified.
void conjoin_guard(Text& guard, const std::string& conjunct);

// update := `update, assignment` (just `assignment` if it was empty); marks it modified.
void append_update(Text& update, const std::string& assignment);

}  // namespace gotiga::models
