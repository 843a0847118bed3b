#pragma once
// The viewer's page around its data (viewer.h): HTML, CSS and the script written for it, with
// three.js and OrbitControls inlined. No network: nothing is loaded from anywhere.

#include <string>
#include <string_view>

namespace rotorlab::report {

std::string ViewerPageHtml(std::string_view title, std::string_view data_json,
                           std::string_view three_js, std::string_view orbit_controls_js);

}  // namespace rotorlab::report
