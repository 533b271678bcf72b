// SPDX-License-Identifier: MIT
// meshdiff-gui [BASE [OTHER]] [--metrics a,b] [--set ID.key=value] [--session S.json]
//              [--mapping ID] [--field NAME] [--layout L] [--shading S] [--size WxH]
//              [--plugin-dir DIR] [--screenshot OUT.png --frames N]
#include <charconv>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app.h"
#include "app_log.h"
#include "meshdiff/errors.h"
#include "meshdiff/output_files.h"
#include "meshdiff/render/renderer.h"
#include "session.h"

namespace {

constexpr const char* usage = R"(usage: meshdiff-gui [BASE [OTHER]] [options]
  --metrics a,b          metrics to compute (default: distance)
  --set ID.key=value     a parameter of any component (repeatable)
  --session FILE         open a saved session (JSON)
  --mapping ID           mapping of the difference view (default: rainbow / coolwarm)
  --field NAME           field shown first (default: the first one)
  --layout L             side-by-side, overlay or single
  --shading S            flat, smooth, wireframe or wireframe-shaded
  --size WxH             window size in pixels (default 1400x860)
  --plugin-dir DIR       also load plugins from DIR (repeatable)
  --simplify ID:RATIO    simplify BASE with a simplifier plugin; OTHER is its output
  --inspect X,Y          click the window pixel X,Y once the result is shown
  --report R.json        write the first result's report (as meshdiff compare --report)
  --csv R.csv            ... its per-vertex fields as CSV (as --csv)
  --fields R.ply         ... BASE with its fields as PLY (as --fields)
  --time T               ranked-animation time in [0, 1] shown first (mapping.animation)
  --save-session FILE    write the session JSON once the first result is in
  --save-views DIR       write each view as DIR/view_NAME.png once the first result is in
  --cancel-after S       press Cancel S seconds into the first computation
  --screenshot OUT.png   write the window after --frames N idle frames and exit
  --frames N             frames to draw after the last computation ends
  --orbit N              turn the camera 360° in N frames once the result is shown, then
                         print the drawing time per frame (mean, max) and at rest
  -v, --verbose          log at debug level (plugin loading, timings); the Log panel shows it
  --log-level L          trace, debug, info, warn (default) or error; MESHDIFF_LOG=L too
  --log-file FILE        append the log to FILE, timestamped, at the level but at least info
)";

std::vector<std::string> split(const std::string& s)
{
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string part; std::getline(in, part, ',');) {
        if (!part.empty()) {
            out.push_back(part);
        }
    }
    return out;
}

bool parse_int(const std::string& s, int& out)
{
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

int main(int argc, char** argv)
{
    meshdiff::gui::AppOptions o;
    std::vector<std::string> positional;
    const std::vector<std::string> args(argv + 1, argv + argc);
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= args.size()) {
                std::cerr << "meshdiff-gui: " << a << " needs a value\n" << usage;
                std::exit(2);
            }
            return args[++i];
        };
        if (a == "--help" || a == "-h") {
            std::cout << usage;
            return 0;
        } else if (a == "--metrics") {
            o.metrics = split(value());
        } else if (a == "--set") {
            const std::string kv = value();
            const auto eq = kv.find('=');
            if (eq == std::string::npos) {
                std::cerr << "meshdiff-gui: --set expects ID.key=value\n";
                return 2;
            }
            o.overrides[kv.substr(0, eq)] = kv.substr(eq + 1);
        } else if (a == "--session") {
            o.session = value();
        } else if (a == "--mapping") {
            o.mapping = value();
        } else if (a == "--field") {
            o.field = value();
        } else if (a == "--layout") {
            o.layout = value();
        } else if (a == "--shading") {
            o.shading = value();
        } else if (a == "--report") {
            o.report = value();
        } else if (a == "--csv") {
            o.csv = value();
        } else if (a == "--fields") {
            o.fields = value();
        } else if (a == "--save-views") {
            o.save_views = value();
        } else if (a == "--save-session") {
            o.save_session = value();
        } else if (a == "--cancel-after") {
            const std::string v = value();
            char* end = nullptr;
            o.cancel_after = std::strtod(v.c_str(), &end);
            if (end == v.c_str() || *end != '\0' || !(o.cancel_after >= 0)) {
                std::cerr << "meshdiff-gui: --cancel-after expects seconds\n";
                return 2;
            }
        } else if (a == "--time") {
            const std::string v = value();
            char* end = nullptr;
            o.time = std::strtod(v.c_str(), &end);
            if (end == v.c_str() || *end != '\0' || !(o.time >= 0 && o.time <= 1)) {
                std::cerr << "meshdiff-gui: --time expects a number in [0, 1]\n";
                return 2;
            }
        } else if (a == "--simplify") {
            o.simplify = value();
        } else if (a == "--inspect") {
            const std::string v = value();
            const auto c = v.find(',');
            int x = 0, y = 0;
            if (c == std::string::npos || !parse_int(v.substr(0, c), x) ||
                !parse_int(v.substr(c + 1), y) || x < 0 || y < 0) {
                std::cerr << "meshdiff-gui: --inspect expects X,Y in window pixels\n";
                return 2;
            }
            o.inspect_x = x;
            o.inspect_y = y;
        } else if (a == "--orbit") {
            if (!parse_int(value(), o.orbit) || o.orbit < 1 || o.orbit > 100000) {
                std::cerr << "meshdiff-gui: --orbit expects a number of steps (1 or more)\n";
                return 2;
            }
        } else if (a == "--log-level") {
            o.log_level = value();
        } else if (a == "--log-file") {
            o.log_file = value();
        } else if (a == "-v" || a == "--verbose") {
            o.verbose = true;
        } else if (a == "--plugin-dir") {
            o.plugin_dirs.push_back(value());
        } else if (a == "--screenshot") {
            o.screenshot = value();
        } else if (a == "--frames") {
            if (!parse_int(value(), o.frames) || o.frames < 0) {
                std::cerr << "meshdiff-gui: --frames expects a count\n";
                return 2;
            }
        } else if (a == "--size") {
            const std::string v = value();
            const auto x = v.find('x');
            if (x == std::string::npos || !parse_int(v.substr(0, x), o.width) ||
                !parse_int(v.substr(x + 1), o.height) || o.width < 320 || o.height < 240 ||
                o.width > 8192 || o.height > 8192) {
                std::cerr << "meshdiff-gui: --size expects WxH, at least 320x240\n";
                return 2;
            }
        } else if (!a.empty() && a[0] == '-' && a != "-") {
            std::cerr << "meshdiff-gui: unknown option " << a << "\n" << usage;
            return 2;
        } else {
            positional.push_back(a);
        }
    }
    if (positional.size() > 2) {
        std::cerr << "meshdiff-gui: at most two meshes (BASE OTHER)\n" << usage;
        return 2;
    }
    if (!positional.empty()) {
        o.base = positional[0];
    }
    if (positional.size() > 1) {
        o.other = positional[1];
    }
    if (!o.screenshot.empty() && o.frames == 0) {
        o.frames = 3;
    }
    // Bad options and outputs stop here, before a window opens or anything is computed.
    try {
        if (!o.layout.empty()) {
            (void)meshdiff::gui::parse_layout(o.layout);
        }
        if (!o.shading.empty()) {
            (void)meshdiff::render::parse_shading(o.shading);
        }
        meshdiff::app::AppLogOptions lo;
        lo.level = o.log_level;
        lo.verbose = o.verbose;
        (void)meshdiff::app::requested_level(lo);
        std::vector<meshdiff::InputSource> inputs;
        for (const auto& [role, path] : {std::pair{"BASE", &o.base}, std::pair{"OTHER", &o.other},
                                         std::pair{"--session", &o.session}}) {
            if (!path->empty()) {
                inputs.push_back({role, *path});
            }
        }
        std::vector<meshdiff::OutputTarget> outputs;
        for (const auto& [option, path] :
             {std::pair{"--report", &o.report}, std::pair{"--csv", &o.csv},
              std::pair{"--fields", &o.fields}, std::pair{"--save-session", &o.save_session},
              std::pair{"--screenshot", &o.screenshot}, std::pair{"--log-file", &o.log_file}}) {
            if (!path->empty()) {
                outputs.push_back({option, *path});
            }
        }
        if (!o.save_views.empty()) {
            outputs.push_back({"--save-views", o.save_views, true});
        }
        meshdiff::check_outputs(inputs, outputs);
    } catch (const meshdiff::Error& e) {
        std::cerr << "meshdiff-gui: error: " << meshdiff::escape_control(e.what()) << "\n";
        return 2;
    }
    return meshdiff::gui::run_app(o);
}
