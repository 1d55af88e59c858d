#pragma once
/// \file text_template.hpp
/// Text templates with named placeholders: the explanations of the reproduction report are kept as
/// Markdown files (docs/report/*.md.in) in which the engine fills in the numbers.

#include <map>
#include <string>

namespace liftdyn::report {

/// Values of the placeholders of one template, by name.
using TemplateValues = std::map<std::string, std::string>;

/// Replaces every `{{name}}` of `text` (name: letters, digits, '_' and '.') by values.at(name).
/// Strict both ways, so that a template and the code that fills it cannot drift apart: throws
/// std::invalid_argument naming the label, the placeholder and its line when a placeholder has no
/// value or is malformed (an unclosed "{{"), and naming the value when one is never used.
std::string fill_template(const std::string& text, const TemplateValues& values, const std::string& label);

}  // namespace liftdyn::report
