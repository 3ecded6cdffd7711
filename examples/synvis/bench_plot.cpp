#include "examples/synvis/bench_plot.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace synvis::cli {
namespace {

std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\\\"") : std::string(1, c);
    return out + "\"";
}

std::string shellQuoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace

bool gnuplotAvailable() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string writePlot(const PlotSpec& spec) {
    const std::string script_path = spec.png_path.substr(0, spec.png_path.rfind('.')) + ".gp";
    std::ostringstream gp;
    const int panels = int(spec.panels.size());
    gp << "# " << spec.title << "\n";
    gp << "set terminal pngcairo size " << (panels > 1 ? 560 * panels : 760) << ",460 noenhanced font 'sans,9'\n";
    gp << "set output " << quoted(spec.png_path) << "\n";
    gp << "set key top left font 'sans,8'\nset grid\n";
    if (spec.log_x) gp << "set logscale x 2\n";
    if (spec.log_y) gp << "set logscale y\n";
    gp << "set xlabel " << quoted(spec.x_label) << "\nset ylabel " << quoted(spec.y_label) << "\n";
    // Data first, as named blocks: one per series.
    for (int p = 0; p < panels; ++p)
        for (std::size_t s = 0; s < spec.panels[std::size_t(p)].series.size(); ++s) {
            gp << "$d" << p << "_" << s << " << EOD\n";
            for (const auto& [x, y] : spec.panels[std::size_t(p)].series[s].points) gp << x << " " << y << "\n";
            gp << "EOD\n";
        }
    if (panels > 1) gp << "set multiplot layout 1," << panels << " title " << quoted(spec.title) << "\n";
    else gp << "set title " << quoted(spec.title) << "\n";
    for (int p = 0; p < panels; ++p) {
        const PlotPanel& panel = spec.panels[std::size_t(p)];
        if (panels > 1) gp << "set title " << quoted(panel.title) << "\n";
        gp << "plot ";
        for (std::size_t s = 0; s < panel.series.size(); ++s)
            gp << (s ? ", \\\n     " : "") << "$d" << p << "_" << s << " using 1:2 with linespoints lw 1.5 pt " << (s % 12) + 1
               << " title " << quoted(panel.series[s].title);
        if (panel.series.empty()) gp << "NaN notitle";
        gp << "\n";
    }
    if (panels > 1) gp << "unset multiplot\n";
    {
        std::ofstream out(script_path, std::ios::binary | std::ios::trunc);
        out << gp.str();
        if (!out) return "cannot write " + script_path;
    }
    if (!gnuplotAvailable()) return "gnuplot is not installed (Debian: apt-get install gnuplot-nox); the script is " + script_path;
    const std::string command = "gnuplot " + shellQuoted(script_path) + " >/dev/null 2>&1";
    if (std::system(command.c_str()) != 0) return "gnuplot failed on " + script_path;
    return {};
}

}  // namespace synvis::cli
