#include "viewer/page.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <stdexcept>

#include "compiler/compile.hpp"
#include "diagnostics/render.hpp"
#include "runtime/forward_kinematics.hpp"
#include "viewer/assets.hpp"

namespace hal::viewer {

std::string_view role_name(Role role) {
    switch (role) {
    case Role::script: return "script";
    case Role::capture: return "capture";
    case Role::reconstruction: return "reconstruction";
    }
    return "capture";
}

bool has_three() { return !assets::three_core.empty() && !assets::three_module.empty(); }
std::string_view three_version() { return assets::three_version; }

std::string base64(std::string_view bytes) {
    static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    auto byte = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k])); };
    for (; i + 3 <= bytes.size(); i += 3) {
        std::uint32_t v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
        out += digits[v >> 18];
        out += digits[(v >> 12) & 63];
        out += digits[(v >> 6) & 63];
        out += digits[v & 63];
    }
    if (std::size_t rest = bytes.size() - i; rest > 0) {
        std::uint32_t v = byte(i) << 16 | (rest == 2 ? byte(i + 1) << 8 : 0);
        out += digits[v >> 18];
        out += digits[(v >> 12) & 63];
        out += rest == 2 ? digits[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

std::string script_safe_json_string(std::string_view text) {
    // json_quote's escapes never contain '<', '>' or '&': escaping them after is exact
    std::string out;
    for (char c : json_quote(text)) {
        if (c == '<' || c == '>' || c == '&') out += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
        else out += c;
    }
    return out;
}

namespace {

using Out = std::back_insert_iterator<std::string>;

// JSON has no NaN or infinity: they are written as null.
void number(std::string& s, double v) {
    if (std::isfinite(v)) fmt::format_to(Out(s), "{}", v);
    else s += "null";
}

void vector3(std::string& s, const Eigen::Vector3d& v) {
    s += '[';
    number(s, v.x());
    s += ',';
    number(s, v.y());
    s += ',';
    number(s, v.z());
    s += ']';
}

void skeleton_json(std::string& s, const runtime::Skeleton& skeleton) {
    s += fmt::format("{{\"source\":\"{}\",\"joints\":[", skeleton.source == runtime::Skeleton::Source::asf ? "asf" : "bvh");
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
        const runtime::Joint& joint = skeleton.joints[j];
        s += j ? ",{" : "{";
        s += "\"name\":" + script_safe_json_string(joint.name);
        s += fmt::format(",\"parent\":{},\"offset\":", joint.parent);
        vector3(s, joint.offset);
        s += ",\"channels\":[";
        for (std::size_t c = 0; c < joint.channels.size(); ++c)
            s += fmt::format("{}{}", c ? "," : "", static_cast<int>(joint.channels[c]));
        s += "],\"order\":\"" + joint.rotation_order.name() + "\"";
        if (!joint.pre.isIdentity(0)) {
            s += ",\"pre\":[";
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c) {
                    if (r || c) s += ',';
                    number(s, joint.pre(r, c));
                }
            s += ']';
        }
        if (joint.end_site) {
            s += ",\"end\":";
            vector3(s, *joint.end_site);
        }
        s += '}';
    }
    s += "]}";
}

// The box holding every joint and end site on every frame (the rest pose
// for a clip of no frames).
void bounds_json(std::string& s, const runtime::Motion& motion) {
    runtime::ForwardKinematics fk(motion.skeleton);
    runtime::Pose pose;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
    auto extend = [&](const runtime::Pose& p) {
        for (const auto& q : p.joints) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
        for (const auto& q : p.end_sites) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    };
    if (motion.clip.frames == 0) {
        fk.pose(nullptr, pose);
        extend(pose);
    }
    for (std::size_t f = 0; f < motion.clip.frames; ++f) {
        fk.pose(motion.clip.frame(f), pose);
        extend(pose);
    }
    if (!(lo.allFinite() && hi.allFinite())) lo = hi = Eigen::Vector3d::Zero();
    s += "{\"min\":";
    vector3(s, lo);
    s += ",\"max\":";
    vector3(s, hi);
    s += '}';
}

// The clip's values as little-endian float32, frame-major, in base64.
std::string values_base64(const runtime::Clip& clip) {
    std::string bytes(clip.values.size() * 4, '\0');
    for (std::size_t i = 0; i < clip.values.size(); ++i) {
        std::uint32_t u = std::bit_cast<std::uint32_t>(static_cast<float>(clip.values[i]));
        for (int k = 0; k < 4; ++k) bytes[4 * i + static_cast<std::size_t>(k)] = static_cast<char>((u >> (8 * k)) & 0xff);
    }
    return base64(bytes);
}

const char* form_name(checked::TrackForm form) {
    switch (form) {
    case checked::TrackForm::quantitative: return "quantitative";
    case checked::TrackForm::constant: return "constant";
    case checked::TrackForm::qualitative: return "qualitative";
    }
    return "quantitative";
}

void script_json(std::string& s, const checked::Script& script, const runtime::Skeleton& skeleton) {
    s += "{\"rate\":";
    number(s, script.rate);
    const checked::Action* action = script.actions.empty() ? nullptr : &script.actions.front();
    s += ",\"action\":" + script_safe_json_string(action ? action->name : "");
    s += ",\"tracks\":[";
    if (action)
        for (std::size_t t = 0; t < action->tracks.size(); ++t) {
            const checked::Track& track = action->tracks[t];
            std::string error;
            std::optional<std::size_t> column = compiler::column_of(skeleton, track, error);
            s += t ? ",{" : "{";
            s += "\"name\":" + script_safe_json_string(track.joint + "." + track.channel);
            s += fmt::format(",\"column\":{},\"kind\":\"{}\",\"form\":\"{}\",\"initial\":", column ? static_cast<long>(*column) : -1L,
                             track.kind == checked::ChannelKind::rotation ? "rotation" : "translation", form_name(track.form));
            number(s, track.initial);
            s += ",\"kinetemes\":\"";
            if (track.form == checked::TrackForm::qualitative)
                for (Kineteme k : track.word) s += to_char(k);
            else
                for (const checked::Atom& a : track.atoms) s += to_char(a.kineteme);
            s += "\",\"frames\":[";
            for (std::size_t a = 0; a < track.atoms.size(); ++a) {
                if (a) s += ',';
                number(s, track.atoms[a].frames);
            }
            s += "],\"displacements\":[";
            for (std::size_t a = 0; a < track.atoms.size(); ++a) {
                if (a) s += ',';
                number(s, track.atoms[a].displacement);
            }
            s += "]}";
        }
    s += "]}";
}

void error_json(std::string& s, const metrics::MotionError& e) {
    s += "{\"mean_angle\":";
    number(s, e.mean_angle);
    s += ",\"max_angle\":";
    number(s, e.max_angle);
    s += ",\"mean_position\":";
    number(s, e.mean_position);
    s += ",\"p99_position\":";
    number(s, e.p99_position);
    s += ",\"max_position\":";
    number(s, e.max_position);
    s += ",\"height\":";
    number(s, e.height);
    s += fmt::format(",\"frames\":{}}}", e.frames);
}

std::string html_escape(std::string_view text) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '&': out += "&amp;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

// three's two modules as data: URLs in an import map: `three` (the module
// build, whose imports of './three.core.js' become the bare name
// 'hal-three-core', since a relative name has no meaning inside a data: URL)
// and `hal-three-core`.
std::string import_map() {
    std::string module(assets::three_module);
    const std::string from = "'./three.core.js'", to = "'hal-three-core'";
    std::size_t replaced = 0;
    for (std::size_t at = module.find(from); at != std::string::npos; at = module.find(from, at + to.size())) {
        module.replace(at, from.size(), to);
        ++replaced;
    }
    if (replaced == 0) throw std::logic_error("three.module.js does not import './three.core.js'");
    return "{\"imports\":{\"three\":\"data:text/javascript;base64," + base64(module) +
           "\",\"hal-three-core\":\"data:text/javascript;base64," + base64(assets::three_core) + "\"}}";
}

}  // namespace

std::string page_data(const std::vector<ViewMotion>& motions, const PageOptions& options) {
    std::string s = fmt::format("{{\"format\":1,\"three\":{},\"title\":{},\"up\":\"{}\",\"layout\":\"{}\",\"motions\":[",
                                script_safe_json_string(assets::three_version), script_safe_json_string(options.title),
                                options.up == Up::z ? "z" : "y", options.layout == Layout::overlay ? "overlay" : "side");
    for (std::size_t m = 0; m < motions.size(); ++m) {
        const ViewMotion& v = motions[m];
        const runtime::Clip& clip = v.motion.clip;
        s += m ? ",{" : "{";
        s += "\"name\":" + script_safe_json_string(v.name);
        s += ",\"path\":" + script_safe_json_string(v.path);
        s += fmt::format(",\"role\":\"{}\",\"method\":{},\"rate\":", role_name(v.role), script_safe_json_string(v.method));
        number(s, clip.rate());
        s += fmt::format(",\"frames\":{},\"channels\":{},\"height\":", clip.frames, clip.channels);
        number(s, runtime::skeleton_height(v.motion.skeleton));
        s += ",\"skeleton\":";
        skeleton_json(s, v.motion.skeleton);
        s += ",\"bounds\":";
        bounds_json(s, v.motion);
        s += ",\"script\":";
        if (v.script) script_json(s, *v.script, v.motion.skeleton);
        else s += "null";
        s += fmt::format(",\"reference\":{},\"error\":", v.reference);
        if (v.error) error_json(s, *v.error);
        else s += "null";
        s += ",\"values\":\"" + values_base64(clip) + "\"}";
    }
    s += "]}";
    return s;
}

std::string render_page(const std::vector<ViewMotion>& motions, const PageOptions& options) {
    if (!has_three()) throw std::logic_error("render_page: built without three.js");
    std::string title = options.title;
    if (title.empty())
        for (std::size_t m = 0; m < motions.size(); ++m) title += (m ? ", " : "") + motions[m].name;
    PageOptions named = options;
    named.title = title;
    // The template's markers, each replaced once, in order of appearance.
    const std::string_view page = assets::view_html;
    const std::pair<std::string_view, std::string> parts[] = {
        {"@HAL_TITLE@", html_escape(title) + " - hal view"},
        {"@HAL_STYLE@", std::string(assets::view_css)},
        {"@HAL_IMPORTMAP@", import_map()},
        {"@HAL_DATA@", page_data(motions, named)},
        {"@HAL_SCRIPT@", std::string(assets::view_js)},
    };
    std::string out;
    std::size_t at = 0;
    for (const auto& [marker, text] : parts) {
        std::size_t found = page.find(marker, at);
        if (found == std::string_view::npos) throw std::logic_error(fmt::format("view.html has no {}", marker));
        out.append(page.substr(at, found - at));
        out += text;
        at = found + marker.size();
    }
    out.append(page.substr(at));
    return out;
}

}  // namespace hal::viewer
