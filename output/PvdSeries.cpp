#include "output/PvdSeries.hpp"
#include <fmt/format.h>
#include "output/AtomicFile.hpp"

namespace wingbeat::output {

namespace {
std::string escapeXml(const std::string& s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}
std::string escapeJson(const std::string& s) {
  std::string r;
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r;
}
}  // namespace

std::string PvdSeries::seriesJson() const {
  std::string s = "{\n  \"file-series-version\": \"1.0\",\n  \"files\": [\n";
  for (std::size_t i = 0; i < entries_.size(); ++i)
    s += fmt::format("    {{ \"name\": \"{}\", \"time\": {:.17g} }}{}\n", escapeJson(entries_[i].file),
                     entries_[i].time_s, i + 1 < entries_.size() ? "," : "");
  s += "  ]\n}\n";
  return s;
}

std::string PvdSeries::xml() const {
  std::string s =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const Entry& e : entries_)
    s += fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time_s,
                     escapeXml(e.file));
  s += "  </Collection>\n</VTKFile>\n";
  return s;
}

void PvdSeries::restore(std::vector<Entry> entries) {
  entries_ = std::move(entries);
  writeFileAtomically(path_, xml());
  if (!seriesPath_.empty()) writeFileAtomically(seriesPath_, seriesJson());
}

std::uintmax_t PvdSeries::add(double time_s, const std::string& relativeFile) {
  entries_.push_back({time_s, relativeFile});
  const std::string text = xml();
  writeFileAtomically(path_, text);
  std::uintmax_t bytes = text.size();
  if (!seriesPath_.empty()) {
    const std::string json = seriesJson();
    writeFileAtomically(seriesPath_, json);
    bytes += json.size();
  }
  return bytes;
}

}  // namespace wingbeat::output
