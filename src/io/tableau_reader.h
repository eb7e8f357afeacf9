// What odesim and its tableau reader, the helper program odesim-tableau (io/tableau_reader.cpp), say to
// each other. The reader reads tableau files (the TOML with toml++, each arithmetic coefficient with
// muParser) in a process of its own, so that odesim itself links neither library nor the OpenMP runtime
// muParser links, and can be one static executable that starts without the dynamic loader.
// io/tableau_file.cpp runs it the first time a tableau is read.
//
//   odesim-tableau read      stdin: frames SOURCE, TEXT, SOURCE, TEXT, ...  stdout: a TableauRecord, then
//                            frames NAME, SUMMARY, ERROR, for each file in turn
//   odesim-tableau evaluate  stdin: frames EXPRESSION, ...  stdout: a CoefficientRecord, then a frame
//   PROBLEM,
//                            for each
//
// A frame is its length (a std::uint64_t) and its bytes. Both programs come from one build, so the records
// cross as their bytes. The reader exits 0 when it has answered every request (a file it refuses is an
// answer: ok = 0 and the one-line refusal in ERROR), 2 when its input is not frames.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace odesim::tableau_reader {

/// The file name of the reader, and the most stages a tableau may have (max_tableau_stages).
inline constexpr const char* file_name = "odesim-tableau";
inline constexpr int max_stages = 16;

/// A tableau file, read.
struct TableauRecord {
    int ok;     ///< 0: refused (ERROR says why)
    int stages; ///< s, the length of b
    int has_b_hat;
    int has_order;
    int order;                         ///< the declared order, when has_order
    double a[max_stages * max_stages]; ///< s × s, row by row
    double b[max_stages];
    double c[max_stages];
    double b_hat[max_stages]; ///< when has_b_hat
};

/// A coefficient's arithmetic, evaluated.
struct CoefficientRecord {
    int ok; ///< 0: no value (PROBLEM says why)
    double value;
};

inline void write_frame(std::string& out, std::string_view bytes) {
    const std::uint64_t size = bytes.size();
    out.append(reinterpret_cast<const char*>(&size), sizeof size);
    out.append(bytes);
}

template <class Record>
void write_record(std::string& out, const Record& record) {
    out.append(reinterpret_cast<const char*>(&record), sizeof record);
}

/// Reads from `in` at `pos`, advancing it: nothing when the bytes run out.
inline std::optional<std::string_view> read_frame(std::string_view in, std::size_t& pos) {
    std::uint64_t size = 0;
    if (in.size() - pos < sizeof size) {
        return std::nullopt;
    }
    in.copy(reinterpret_cast<char*>(&size), sizeof size, pos);
    pos += sizeof size;
    if (in.size() - pos < size) {
        return std::nullopt;
    }
    const std::string_view bytes = in.substr(pos, size);
    pos += size;
    return bytes;
}

template <class Record>
bool read_record(std::string_view in, std::size_t& pos, Record& record) {
    if (in.size() - pos < sizeof record) {
        return false;
    }
    in.copy(reinterpret_cast<char*>(&record), sizeof record, pos);
    pos += sizeof record;
    return true;
}

} // namespace odesim::tableau_reader
