#pragma once
// The JSON form of a Document (output.hpp): Json::dump(2) of the document, written a table row at a time.

#include <nlohmann/json.hpp>
#include <string>

#include "output.hpp"

namespace liftdyn::cli {

using Json = nlohmann::ordered_json;

/// The document as JSON with its `units` object last.
std::string render_json(const Document& document, const Json& units);

}  // namespace liftdyn::cli
