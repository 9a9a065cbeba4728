#pragma once
// Writing a roster file so that a failure never leaves half of it: the text goes to FILE.tmp,
// which then replaces FILE in one rename. Used by saveRoster (roster_write.cpp) and
// saveMocapSettings (roster_mocap_file.cpp).
#include <filesystem>
#include <string>

namespace ns::station {

// Throws RosterError ("cannot write the file" / "cannot replace the file: why"); the temporary
// file is removed on failure and FILE is untouched.
void replaceRosterFile(const std::filesystem::path& path, const std::string& text);

}  // namespace ns::station
