#pragma once
// The console's "Save to roster" of the motion-capture settings (app/ui/mocap_settings_dialog.hpp):
// the settings go into the roster file's motion_capture section (or its `mocap:` spelling)
// and every other key of the file stays as it was — the vehicles, Crazyswarm's own keys
// (firmware_params, robot_types, ...), the section's keys the station does not set. The file is
// edited as a yaml-cpp node tree, so its comments and key order within the section are not kept
// (yaml-cpp does not keep comments); rosterToYaml()/saveRoster() (roster.hpp) rewrite a whole
// roster instead and drop what the station does not know.
#include <filesystem>

#include "app/station/roster.hpp"

namespace ns::station {

// The text of `yaml_text` with its motion_capture section set to `settings`. Where the file
// spells a key another accepted way (multicast_address, scale or length_unit) that spelling is
// kept. Throws RosterError when the text does not parse, or when the result would not load.
std::string withMocapSettings(const std::string& yaml_text, const MocapSettings& settings,
                              const std::string& source = "roster");
// withMocapSettings() on the file at `path`, written to a temporary file beside it and renamed
// over it, so a failed save leaves the old file whole. Throws RosterError.
void saveMocapSettings(const std::filesystem::path& path, const MocapSettings& settings);

}  // namespace ns::station
