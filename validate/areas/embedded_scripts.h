// Scripts the harness runs in external peers (validate/areas/scripts/), embedded at build time
// (cmake/OcularEmbed.cmake) so that the binary does not depend on the source tree.
#pragma once
#include <string>
#include <vector>

namespace ocular::validate {

const std::string* script_source(const std::string& name);  // nullptr when unknown
std::vector<std::string> script_source_names();

}  // namespace ocular::validate
