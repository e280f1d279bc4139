#pragma once
// Plots with gnuplot (pngcairo): a PlotSpec names the data CSV (columns by header name)
// and the series of one or more panels; write_plot writes NAME.gp beside NAME.png in the
// output folder and runs gnuplot there, so `cd DIR && gnuplot NAME.gp` redraws the figure.
// When gnuplot is not installed a warning goes to stderr and the .gp and data stay: that
// is not an error (the results are the CSV/JSON files).
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gts {

struct PlotSeries {
  std::string x, y;             // column names in the data CSV, or a gnuplot expression in
                                // parentheses, e.g. "(column(\"ref\") - column(\"theta_l\"))"
  std::string title;            // legend entry (gnuplot enhanced text: θ_l gives a subscript)
  std::string style = "lines";  // gnuplot "with" style: lines, points, steps, linespoints
  double line_width = 1.5;
  std::string color;  // e.g. "#1f77b4"; "" = gnuplot's default sequence
  std::string dash;   // gnuplot dashtype, e.g. "2"; "" = solid
  std::string data;   // other CSV for this series; "" = the PlotSpec's data
};

// A horizontal line across the panel (e.g. a deadzone break point), with a legend entry.
struct PlotHLine {
  double y = 0.0;
  std::string title;
  std::string color = "#555555";
  std::string dash = "2";
};

struct PlotPanel {
  std::string title;
  std::string xlabel, ylabel;  // with units, e.g. "t [s]"
  std::vector<PlotSeries> series;
  std::vector<PlotHLine> hlines;
  std::optional<std::pair<double, double>> band;  // shaded y-band [lo, hi] (e.g. -α_l..α_r)
  std::string band_title;                         // legend text of the band ("" = none)
  std::optional<std::pair<double, double>> xrange, yrange;
  bool logx = false, logy = false;
  std::string key = "top right";  // gnuplot key position; "off" hides the legend; "below …":
                                  // under the panel, with a bottom margin for one row
};

struct PlotSpec {
  std::string name;               // files NAME.gp and NAME.png in the output folder
  std::string title;              // figure title (above all panels)
  std::string data;               // data CSV, relative to the output folder (or absolute)
  std::vector<PlotPanel> panels;  // stacked vertically (multiplot) when more than one
  int width = 900, height = 550;  // pixels
};

enum class PlotOutcome { drawn, gnuplot_missing, gnuplot_failed };

// `text` with gnuplot's enhanced-text specials (_ ^ { } @ & ~) escaped, for user text such
// as problem names that must print literally.
std::string plot_literal(const std::string& text);

// The gnuplot script of `spec` (pure: no files touched).
std::string gnuplot_script(const PlotSpec& spec);
// True when a `gnuplot` executable is on the PATH (checked once per process).
bool gnuplot_available();
// Writes DIR/NAME.gp and, if gnuplot is present, DIR/NAME.png. The data CSV must already
// be in DIR (or be absolute). Warns on stderr when gnuplot is missing or fails.
PlotOutcome write_plot(const std::string& dir, const PlotSpec& spec);

}  // namespace gts
