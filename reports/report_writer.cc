#include "reports/report_writer.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace braver {
namespace {

std::string Html(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string Cell(const std::string& s) {  // a markdown table cell: no pipes or newlines
  std::string o;
  for (char c : s) o += (c == '|') ? '/' : (c == '\n' ? ' ' : c);
  return o;
}

std::string Base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += k[v >> 18], out += k[(v >> 12) & 63], out += k[(v >> 6) & 63], out += k[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += k[v >> 18], out += k[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// A markdown table (header, separator, rows) as an HTML table.
std::string MdTableToHtml(const std::string& md) {
  std::ostringstream o;
  std::istringstream in(md);
  int line_no = 0;
  o << "<table>";
  for (std::string line; std::getline(in, line); ++line_no) {
    if (line.empty() || line[0] != '|') continue;
    if (line_no == 1) continue;  // |---|---|
    std::vector<std::string> cells;
    std::string cell;
    for (size_t k = 1; k < line.size(); ++k) {
      if (line[k] != '|') {
        cell += line[k];
        continue;
      }
      const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
      cell.clear();
    }
    o << "<tr>";
    for (const auto& c : cells) o << (line_no == 0 ? "<th>" : "<td>") << Html(c) << (line_no == 0 ? "</th>" : "</td>");
    o << "</tr>";
  }
  o << "</table>\n";
  return o.str();
}

std::string VerdictClass(Verdict v) {
  return v == Verdict::kHolds ? "holds" : v == Verdict::kOrderingOnly ? "ordering" : "fails";
}

std::string HeaderLines(const ReportHeader& h) {
  char wall[64];
  std::snprintf(wall, sizeof wall, "%.1f s", h.wall_time_s);
  return "Commit " + h.commit + " · " + h.date + " · " + h.machine + " · total wall time " + wall + " with --jobs " +
         std::to_string(h.jobs) + (h.quick ? " · QUICK MODE (shorter runs, fewer seeds: a pipeline check, not the results)" : "");
}

}  // namespace

std::string SummaryTable(const std::vector<Section>& sections) {
  std::ostringstream o;
  o << "| section | claim | paper | ours | verdict |\n|---|---|---|---|---|\n";
  for (const auto& s : sections)
    for (const auto& r : s.rows)
      o << "| " << Cell(s.id) << " | " << Cell(r.claim) << " | " << Cell(r.paper) << " | " << Cell(r.ours) << " | "
        << ToString(r.verdict) << " |\n";
  return o.str();
}

std::string ReportMarkdown(const ReportHeader& h, const std::vector<Section>& sections) {
  std::ostringstream o;
  o << "# The paper reproduced in simulation\n\n" << HeaderLines(h) << "\n\n## Summary\n\n" << SummaryTable(sections);
  for (const auto& s : sections) {
    o << "\n## " << s.title << "\n\nThe paper: \"" << s.paper_claim << "\"\n\nVerdict: **" << ToString(s.verdict()) << "**\n\n";
    o << "| claim | paper | ours | verdict |\n|---|---|---|---|\n";
    for (const auto& r : s.rows)
      o << "| " << Cell(r.claim) << " | " << Cell(r.paper) << " | " << Cell(r.ours) << " | " << ToString(r.verdict) << " |\n";
    if (!s.table_md.empty()) o << "\n" << s.table_md;
    for (const auto& r : s.reasons) o << "\n- " << r;
    if (!s.reasons.empty()) o << "\n";
    if (!s.runs.empty()) {
      o << "\nRuns:";
      for (const auto& r : s.runs) o << " `" << r << "`";
      o << "\n";
    }
  }
  return o.str();
}

std::string ReportHtml(const ReportHeader& h, const std::vector<Section>& sections, const std::string& report_dir,
                       const std::string& figures_dir) {
  std::ostringstream o;
  o << "<!doctype html><html><head><meta charset=\"utf-8\"><title>BRAVER: the paper reproduced</title><style>"
       "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}"
       "table{border-collapse:collapse;margin:0.6em 0}td,th{border:1px solid #ccc;padding:3px 8px;font-size:13px;vertical-align:top}"
       "th{background:#f2f2f2}.v{font-weight:bold;padding:2px 8px;border-radius:4px;white-space:nowrap}"
       ".holds{background:#d6f5d6;color:#135c13}.ordering{background:#fff1c2;color:#6b5200}.fails{background:#fbd3d3;color:#7a1010}"
       "img{max-width:100%;border:1px solid #ddd}.meta{color:#666;font-size:13px}li{margin:0.3em 0}"
       "</style></head><body>\n<h1>The paper reproduced in simulation</h1>\n<p class=\"meta\">" << Html(HeaderLines(h))
    << "</p>\n<h2>Summary</h2>\n<table><tr><th>section</th><th>claim</th><th>paper</th><th>ours</th><th>verdict</th></tr>\n";
  for (const auto& s : sections)
    for (const auto& r : s.rows)
      o << "<tr><td><a href=\"#" << s.id << "\">" << Html(s.id) << "</a></td><td>" << Html(r.claim) << "</td><td>"
        << Html(r.paper) << "</td><td>" << Html(r.ours) << "</td><td><span class=\"v " << VerdictClass(r.verdict) << "\">"
        << ToString(r.verdict) << "</span></td></tr>\n";
  o << "</table>\n";
  for (const auto& s : sections) {
    o << "<h2 id=\"" << s.id << "\">" << Html(s.title) << " <span class=\"v " << VerdictClass(s.verdict()) << "\">"
      << ToString(s.verdict()) << "</span></h2>\n<p><i>The paper:</i> \"" << Html(s.paper_claim) << "\"</p>\n";
    o << "<table><tr><th>claim</th><th>paper</th><th>ours</th><th>verdict</th></tr>";
    for (const auto& r : s.rows)
      o << "<tr><td>" << Html(r.claim) << "</td><td>" << Html(r.paper) << "</td><td>" << Html(r.ours)
        << "</td><td><span class=\"v " << VerdictClass(r.verdict) << "\">" << ToString(r.verdict) << "</span></td></tr>";
    o << "</table>\n";
    if (!s.table_md.empty()) o << MdTableToHtml(s.table_md);
    if (!s.reasons.empty()) {
      o << "<ul>";
      for (const auto& r : s.reasons) o << "<li>" << Html(r) << "</li>";
      o << "</ul>\n";
    }
    if (!s.figure.empty()) {
      std::ifstream f(figures_dir + "/" + s.figure, std::ios::binary);
      std::stringstream bytes;
      bytes << f.rdbuf();
      if (f && !bytes.str().empty())
        o << "<img alt=\"" << Html(s.figure) << "\" src=\"data:image/png;base64," << Base64(bytes.str()) << "\">\n";
      else
        o << "<p><b>The plot " << Html(s.figure) << " is missing</b> (matplotlib for /usr/bin/python3: scripts/setup).</p>\n";
    }
    if (!s.runs.empty()) {
      o << "<p class=\"meta\">Runs:";
      for (const auto& r : s.runs) {
        o << " <a href=\"" << Html(r) << "\">" << Html(r) << "</a>";
        if (std::filesystem::exists(report_dir + "/" + r + "/replay.html"))
          o << " (<a href=\"" << Html(r) << "/replay.html\">replay</a>)";
      }
      o << "</p>\n";
    }
  }
  o << "</body></html>\n";
  return o.str();
}

}  // namespace braver
