#include "app/station/trajectory_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

namespace ns::station {
namespace {

constexpr std::array<const char*, 4> kAxisNames = {"x", "y", "z", "yaw"};

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) {
        return {};
    }
    const auto last = s.find_last_not_of(" \t\r");
    return s.substr(first, last - first + 1);
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const auto comma = line.find(',', start);
        fields.push_back(trim(line.substr(start, comma - start)));
        if (comma == std::string_view::npos) {
            return fields;
        }
        start = comma + 1;
    }
}

bool caseInsensitiveEqual(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
        if (lower(a[i]) != lower(b[i])) {
            return false;
        }
    }
    return true;
}

TrajectoryFileError errorAt(std::size_t line, std::size_t column, std::string message) {
    return TrajectoryFileError{line, column, std::move(message)};
}

// "\"<field>\" <what>", built by appending (GCC 12 warns falsely on operator+ chains here).
std::string quoted(std::string_view field, std::string_view what) {
    std::string out;
    out.reserve(field.size() + what.size() + 3);
    out += '"';
    out += field;
    out += "\" ";
    out += what;
    return out;
}

// One field as a finite float, or why not.
std::optional<std::string> parseNumber(std::string_view field, float& out) {
    if (field.empty()) {
        return "empty field, a number is needed";
    }
    std::string_view digits = field;
    if (digits.front() == '+') {
        digits.remove_prefix(1);  // from_chars refuses the sign the C locale accepts
    }
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), out);
    if (ec == std::errc::result_out_of_range) {
        return quoted(field, "is out of the range of a float");
    }
    if (ec != std::errc() || end != digits.data() + digits.size()) {
        return quoted(field, "is not a number");
    }
    if (!std::isfinite(out)) {
        return quoted(field, "is not a finite number");
    }
    return std::nullopt;
}

// One data row (fields already split) into a piece, or the error.
std::optional<TrajectoryFileError> parsePiece(std::vector<std::string_view> fields,
                                              std::size_t line, ns::crtp::Poly4dPiece& piece) {
    if (fields.size() > 1 && fields.back().empty()) {
        fields.pop_back();  // Crazyswarm ends every row with a comma
    }
    if (fields.size() != kTrajectoryColumns) {
        const std::size_t column = std::min(fields.size(), kTrajectoryColumns) + 1;
        return errorAt(line, fields.size() > kTrajectoryColumns ? column : 0,
                       std::to_string(fields.size()) + " columns; a piece needs " +
                           std::to_string(kTrajectoryColumns) +
                           " (duration, x^0..x^7, y^0..y^7, z^0..z^7, yaw^0..yaw^7)");
    }
    std::array<float, kTrajectoryColumns> values{};
    for (std::size_t c = 0; c < kTrajectoryColumns; ++c) {
        if (auto why = parseNumber(fields[c], values[c])) {
            return errorAt(line, c + 1, *why);
        }
    }
    if (!(values[0] > 0.0f)) {
        std::string why = "the duration must be positive, not ";
        why += fields[0];
        return errorAt(line, 1, std::move(why));
    }
    piece.duration_s = values[0];
    for (std::size_t a = 0; a < 4; ++a) {
        for (std::size_t k = 0; k < ns::crtp::kPolyCoefficients; ++k) {
            piece.axes[a][k] = values[1 + a * ns::crtp::kPolyCoefficients + k];
        }
    }
    return std::nullopt;
}

TrajectoryLoad failed(TrajectoryFileError e) {
    TrajectoryLoad out;
    out.error = std::move(e);
    return out;
}

}  // namespace

double PolyTrajectory::duration_s() const {
    double total = 0.0;
    for (const auto& p : pieces) {
        total += p.duration_s;
    }
    return total * static_cast<double>(playback.time_scale);
}

ns::trajectory::Poly4dState PolyTrajectory::sample(double t_s) const {
    return ns::trajectory::evalPoly4dPlayback(pieces, ns::trajectory::poly4dDuration(pieces),
                                              playback, static_cast<float>(t_s));
}

std::string TrajectoryFileError::describe() const {
    std::string out;
    if (line > 0) {
        out = "line " + std::to_string(line);
        if (column > 0) {
            out += ", column " + std::to_string(column);
            const std::string name = trajectoryColumnName(column);
            if (!name.empty()) {
                out += " (" + name + ")";
            }
        }
        out += ": ";
    }
    return out + message;
}

std::string trajectoryColumnName(std::size_t column) {
    if (column == 1) {
        return "duration";
    }
    if (column < 2 || column > kTrajectoryColumns) {
        return {};
    }
    const std::size_t i = column - 2;
    return std::string(kAxisNames[i / ns::crtp::kPolyCoefficients]) + "^" +
           std::to_string(i % ns::crtp::kPolyCoefficients);
}

TrajectoryLoad parseTrajectoryCsv(std::string_view text) {
    TrajectoryLoad out;
    bool first_row = true;
    std::size_t line_no = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        const auto newline = text.find('\n', start);
        const std::string_view line = trim(text.substr(start, newline - start));
        start = newline == std::string_view::npos ? text.size() : newline + 1;
        ++line_no;
        if (line.empty() || line.front() == '#') {
            continue;
        }
        const std::vector<std::string_view> fields = splitFields(line);
        const bool header = first_row && caseInsensitiveEqual(fields.front(), "duration");
        first_row = false;
        if (header) {
            continue;
        }
        if (out.trajectory.pieces.size() == ns::crtp::kPoly4dMaxPieces) {
            return failed(errorAt(line_no, 0,
                                  "more than " + std::to_string(ns::crtp::kPoly4dMaxPieces) +
                                      " pieces: the trajectory memory holds " +
                                      std::to_string(ns::crtp::kPoly4dMaxPieces) + " (" +
                                      std::to_string(ns::crtp::kTrajectoryMemoryBytes) +
                                      " bytes, " + std::to_string(ns::crtp::kPoly4dBytes) +
                                      " a piece)"));
        }
        ns::crtp::Poly4dPiece piece;
        if (auto e = parsePiece(fields, line_no, piece)) {
            return failed(std::move(*e));
        }
        out.trajectory.pieces.push_back(piece);
    }
    if (out.trajectory.pieces.empty()) {
        return failed(errorAt(0, 0, "no trajectory pieces in the file"));
    }
    return out;
}

TrajectoryLoad loadTrajectoryFile(const std::filesystem::path& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) {
        return failed(errorAt(0, 0, "cannot read " + path.string() + ": " + ec.message()));
    }
    if (size > kTrajectoryFileMaxBytes) {
        return failed(errorAt(0, 0,
                              path.string() + " is " + std::to_string(size) +
                                  " bytes, too long for a trajectory (at most " +
                                  std::to_string(kTrajectoryFileMaxBytes) + ")"));
    }
    std::ifstream f(path, std::ios::binary);
    std::ostringstream text;
    text << f.rdbuf();
    if (!f) {
        return failed(errorAt(0, 0, "cannot read " + path.string()));
    }
    return parseTrajectoryCsv(text.str());
}

std::string formatTrajectoryCsv(const PolyTrajectory& trajectory) {
    std::string out;
    for (std::size_t c = 1; c <= kTrajectoryColumns; ++c) {
        out += trajectoryColumnName(c);
        out += c == kTrajectoryColumns ? '\n' : ',';
    }
    const auto append = [&out](float v, bool last) {
        std::array<char, 32> buf{};
        const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
        out.append(buf.data(), r.ptr);
        out += last ? '\n' : ',';
    };
    for (const auto& piece : trajectory.pieces) {
        append(piece.duration_s, false);
        for (std::size_t a = 0; a < 4; ++a) {
            for (std::size_t k = 0; k < ns::crtp::kPolyCoefficients; ++k) {
                append(piece.axes[a][k], a == 3 && k + 1 == ns::crtp::kPolyCoefficients);
            }
        }
    }
    return out;
}

std::optional<std::string> saveTrajectoryFile(const std::filesystem::path& path,
                                              const PolyTrajectory& trajectory) {
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << formatTrajectoryCsv(trajectory);
        f.flush();
        if (!f) {
            return "cannot write " + tmp.string();
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        return "cannot replace " + path.string();
    }
    return std::nullopt;
}

}  // namespace ns::station
