// hal lsp in process: framing, UTF-16 positions, incremental sync, and the
// server driven through streams as a client would (tests/lsp/lsp_client.py
// drives the real process).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/script_front_end.hpp"
#include "diagnostics/render.hpp"
#include "grammar/parser.hpp"
#include "grammar/printer.hpp"
#include "lsp/completion.hpp"
#include "lsp/documents.hpp"
#include "lsp/hover.hpp"
#include "cli/skeleton_channels.hpp"
#include "lsp/server.hpp"
#include "lsp/transport.hpp"
#include "lsp/uri.hpp"

namespace hal::lsp {
namespace {

using json = nlohmann::json;

std::string read_example(const std::string& name) {
    std::ifstream in(std::string(HAL_EXAMPLES_DIR) + "/" + name, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::string example_uri(const std::string& name) { return uri_of_path(std::string(HAL_EXAMPLES_DIR) + "/" + name); }

TEST(LspTransport, ReadsWhatItWrites) {
    std::stringstream s;
    write_message(s, R"({"a":1})");
    write_message(s, "{}");
    EXPECT_EQ(s.str(), "Content-Length: 7\r\n\r\n{\"a\":1}Content-Length: 2\r\n\r\n{}");
    std::string body;
    ASSERT_EQ(read_message(s, body), ReadStatus::message);
    EXPECT_EQ(body, R"({"a":1})");
    ASSERT_EQ(read_message(s, body), ReadStatus::message);
    EXPECT_EQ(body, "{}");
    EXPECT_EQ(read_message(s, body), ReadStatus::end);
}

TEST(LspTransport, OtherHeadersBareLineFeedsAndBadHeaders) {
    std::stringstream s("content-length:  3\nContent-Type: application/vscode-jsonrpc; charset=utf-8\n\n[1]"
                        "Content-Type: x\r\n\r\n"
                        "Content-Length: 12x\r\n\r\n"
                        "Content-Length: 2\r\n\r\n{}"
                        "Content-Length: 10\r\n\r\n{}");
    std::string body;
    ASSERT_EQ(read_message(s, body), ReadStatus::message);
    EXPECT_EQ(body, "[1]");
    EXPECT_EQ(read_message(s, body), ReadStatus::bad_header);
    EXPECT_EQ(read_message(s, body), ReadStatus::bad_header);
    ASSERT_EQ(read_message(s, body), ReadStatus::message);
    EXPECT_EQ(body, "{}");
    EXPECT_EQ(read_message(s, body), ReadStatus::end);  // cut short
}

TEST(LspDocuments, PositionsCountUtf16Units) {
    // é: 2 bytes, 1 unit; 😀: 4 bytes, 2 units
    std::string text = "ab\n\xC3\xA9x\xF0\x9F\x98\x80y\r\nlast";
    EXPECT_EQ(offset_at(text, {0, 0}), 0u);
    EXPECT_EQ(offset_at(text, {0, 2}), 2u);
    EXPECT_EQ(offset_at(text, {0, 9}), 2u);  // past the line's end: its end
    EXPECT_EQ(offset_at(text, {1, 1}), 5u);  // after é
    EXPECT_EQ(offset_at(text, {1, 2}), 6u);  // after x
    EXPECT_EQ(offset_at(text, {1, 3}), 6u);  // inside the surrogate pair: before the character
    EXPECT_EQ(offset_at(text, {1, 4}), 10u);
    EXPECT_EQ(offset_at(text, {1, 6}), 12u);  // the CR is the line's last character
    EXPECT_EQ(offset_at(text, {2, 4}), text.size());
    EXPECT_EQ(offset_at(text, {7, 0}), text.size());
    EXPECT_EQ(position_at(text, 6), (Position{1, 2}));
    EXPECT_EQ(position_at(text, 10), (Position{1, 4}));
    EXPECT_EQ(position_at(text, 11), (Position{1, 5}));
    EXPECT_EQ(position_at(text, 13), (Position{2, 0}));
    EXPECT_EQ(position_at(text, 999), (Position{2, 4}));
}

TEST(LspDocuments, IncrementalEdits) {
    Documents docs;
    docs.open("u", 1, "hal 1\nrate 120\n");
    ASSERT_TRUE(docs.edit("u", {{1, 5}, {1, 8}}, "60"));
    EXPECT_EQ(docs.find("u")->text, "hal 1\nrate 60\n");
    ASSERT_TRUE(docs.edit("u", {{0, 4}, {1, 0}}, "2\n# x\n"));
    EXPECT_EQ(docs.find("u")->text, "hal 2\n# x\nrate 60\n");
    ASSERT_TRUE(docs.edit("u", {{9, 0}, {9, 0}}, "end"));  // past the end: appended
    EXPECT_EQ(docs.find("u")->text, "hal 2\n# x\nrate 60\nend");
    EXPECT_FALSE(docs.edit("v", {{0, 0}, {0, 0}}, "x"));
    docs.close("u");
    EXPECT_EQ(docs.find("u"), nullptr);
}

TEST(LspUri, PathsAndBack) {
    EXPECT_EQ(path_of_uri("file:///home/a/walk%20slow.hal"), "/home/a/walk slow.hal");
    EXPECT_EQ(path_of_uri("file://localhost/x.hal"), "/x.hal");
    EXPECT_EQ(path_of_uri("untitled:Untitled-1"), std::nullopt);
    EXPECT_EQ(path_of_uri("file://host/x.hal"), std::nullopt);
    EXPECT_EQ(uri_of_path("/home/a/walk slow.hal"), "file:///home/a/walk%20slow.hal");
    EXPECT_EQ(uri_of_path("/a/b/../c.hal"), "file:///a/c.hal");
}

// A client in process: messages in, every message out parsed.
struct Client {
    std::ostringstream out;
    Server server{out};
    std::size_t read = 0;
    int next_id = 1;

    std::vector<json> received() {
        std::istringstream in(out.str().substr(read));
        std::vector<json> messages;
        std::string body;
        while (read_message(in, body) == ReadStatus::message) messages.push_back(json::parse(body));
        read = out.str().size();
        return messages;
    }
    void send(const json& m) { server.handle(m.dump()); }
    void notify(const std::string& method, json params) { send({{"jsonrpc", "2.0"}, {"method", method}, {"params", params}}); }
    // The reply to a request; the notifications before it go to `notes`.
    json request(const std::string& method, json params, std::vector<json>* notes = nullptr) {
        int id = next_id++;
        send({{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}});
        json reply;
        for (json& m : received()) {
            if (m.contains("id") && m["id"] == id && !m.contains("method")) reply = m;
            else if (notes) notes->push_back(m);
        }
        return reply;
    }
    void initialize() {
        json r = request("initialize", {{"capabilities", json::object()}});
        ASSERT_TRUE(r.contains("result"));
        notify("initialized", json::object());
    }
    void open(const std::string& uri, const std::string& text) {
        notify("textDocument/didOpen",
               {{"textDocument", {{"uri", uri}, {"languageId", "hal"}, {"version", 1}, {"text", text}}}});
    }
    // The last diagnostics published for `uri` among `messages`.
    static std::optional<json> diagnostics_for(const std::vector<json>& messages, const std::string& uri) {
        std::optional<json> found;
        for (const json& m : messages)
            if (m.value("method", "") == "textDocument/publishDiagnostics" && m["params"]["uri"] == uri)
                found = m["params"];
        return found;
    }
};

TEST(LspServer, InitializeAnnouncesWhatItDoes) {
    Client c;
    json r = c.request("initialize", {{"capabilities", json::object()}});
    const json& caps = r.at("result").at("capabilities");
    EXPECT_EQ(caps["textDocumentSync"]["change"], 2);
    EXPECT_EQ(caps["documentFormattingProvider"], true);
    EXPECT_TRUE(caps.contains("completionProvider"));
    EXPECT_EQ(r["result"]["serverInfo"]["name"], "hal");
}

TEST(LspServer, ErrorsAreReplies) {
    Client c;
    json early = c.request("textDocument/completion", json::object());
    EXPECT_EQ(early["error"]["code"], -32002);  // not initialized
    c.initialize();
    EXPECT_EQ(c.request("textDocument/rename", json::object())["error"]["code"], -32601);
    EXPECT_EQ(c.request("textDocument/formatting", json::object())["error"]["code"], -32602);  // no textDocument
    EXPECT_EQ(c.request("textDocument/formatting", {{"textDocument", {{"uri", "file:///nothing.hal"}}}})["error"]["code"],
              -32602);
    c.notify("hal/unknown", json::object());
    c.notify("textDocument/didOpen", {{"textDocument", 3}});  // a bad notification: logged
    std::vector<json> out = c.received();
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0]["method"], "window/logMessage");
    c.server.handle("{not json");
    out = c.received();
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0]["error"]["code"], -32700);
    EXPECT_TRUE(out[0]["id"].is_null());
    c.server.handle("{\"jsonrpc\":\"2.0\",\"id\":9,\"method\":\"initialize\",\"params\":" + std::string(100000, '[') +
                    std::string(100000, ']') + "}");
    out = c.received();
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0]["error"]["code"], -32600);  // too deep: refused, not a crash
    c.server.handle("{\"a\":\"" + std::string(1000, '[') + "\",\"jsonrpc\":\"2.0\",\"id\":9,\"method\":\"hal/x\"}");
    out = c.received();
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0]["error"]["code"], -32601);  // brackets in a string do not count
    c.server.handle("[]");
    out = c.received();
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0]["error"]["code"], -32600);
}

// hal check --format=json's diagnostics of `text` as `path` (what
// render_json prints), for comparing with the server's.
std::vector<json> hal_check_json(const std::string& path, const std::string& text) {
    cli::FrontEnd front = cli::run_front_end(SourceFile(path, text), true, true);
    std::vector<json> out;
    for (const Diagnostic& d : front.diagnostics.sorted()) {
        std::ostringstream s;
        render_json(s, front.file(), d);
        out.push_back(json::parse(s.str()));
    }
    return out;
}

TEST(LspServer, DiagnosticsAreHalChecks) {
    // walk.hal with errors: a forbidden transition (with notes), a joint the
    // skeleton does not have (E034), an unknown played action (E085: not
    // reported while the checker finds errors, as in hal check)
    std::string text = read_example("walk.hal");
    auto replace = [&](const std::string& from, const std::string& to) {
        std::size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
    };
    replace("G 40f +25.0  R 26f -22.0", "G 40f +25.0  Y 26f -22.0");  // G->Y (E042)
    replace("  LeftHip.Zrotation", "  LeftHop.Zrotation");  // the track, not the comment above
    replace("play posture", "play postur");
    std::string path = std::string(HAL_EXAMPLES_DIR) + "/walk.hal";
    std::string uri = example_uri("walk.hal");
    std::vector<json> want = hal_check_json(path, text);
    ASSERT_GE(want.size(), 2u);

    Client c;
    c.initialize();
    c.open(uri, text);
    std::optional<json> got = Client::diagnostics_for(c.received(), uri);
    ASSERT_TRUE(got);
    EXPECT_EQ((*got)["version"], 1);
    const json& list = (*got)["diagnostics"];
    ASSERT_EQ(list.size(), want.size());
    std::set<std::string> codes;
    for (std::size_t k = 0; k < want.size(); ++k) {
        const json& d = list[k];
        const json& w = want[k];
        codes.insert(w["code"].get<std::string>());
        EXPECT_EQ(d["code"], w["code"]);
        EXPECT_EQ(d["message"], w["message"]);
        EXPECT_EQ(d["severity"], 1);
        // ASCII text: UTF-16 characters are code-point columns - 1
        EXPECT_EQ(d["range"]["start"]["line"], w["line"].get<int>() - 1);
        EXPECT_EQ(d["range"]["start"]["character"], w["column"].get<int>() - 1);
        EXPECT_EQ(d["range"]["end"]["line"], w["end_line"].get<int>() - 1);
        EXPECT_EQ(d["range"]["end"]["character"], w["end_column"].get<int>() - 1);
        std::size_t notes = w["notes"].size();
        ASSERT_EQ(d.value("relatedInformation", json::array()).size(), notes);
        for (std::size_t n = 0; n < notes; ++n) {
            const json& r = d["relatedInformation"][n];
            EXPECT_EQ(r["message"], w["notes"][n]["message"]);
            EXPECT_EQ(r["location"]["uri"], uri);
            if (w["notes"][n].contains("line"))
                EXPECT_EQ(r["location"]["range"]["start"]["line"], w["notes"][n]["line"].get<int>() - 1);
        }
    }
    EXPECT_TRUE(codes.count("E042")) << "forbidden transition";
    EXPECT_TRUE(codes.count("E034")) << "skeleton check";

    // the joint fixed by an incremental change: E034 gone, the new version
    std::size_t at = text.find("LeftHop.Zrotation");
    Position p = position_at(text, at);
    c.notify("textDocument/didChange",
             {{"textDocument", {{"uri", uri}, {"version", 2}}},
              {"contentChanges", json::array({{{"range", {{"start", {{"line", p.line}, {"character", p.character + 5}}},
                                                          {"end", {{"line", p.line}, {"character", p.character + 6}}}}},
                                               {"text", "i"}}})}});
    text.replace(at + 5, 1, "i");
    std::vector<json> fixed = hal_check_json(path, text);
    got = Client::diagnostics_for(c.received(), uri);
    ASSERT_TRUE(got);
    EXPECT_EQ((*got)["version"], 2);
    ASSERT_EQ((*got)["diagnostics"].size(), fixed.size());
    EXPECT_EQ(fixed.size(), want.size() - 1);  // E034 gone
    for (std::size_t k = 0; k < fixed.size(); ++k) EXPECT_EQ((*got)["diagnostics"][k]["code"], fixed[k]["code"]);
    c.notify("textDocument/didClose", {{"textDocument", {{"uri", uri}}}});
    got = Client::diagnostics_for(c.received(), uri);
    ASSERT_TRUE(got);
    EXPECT_TRUE((*got)["diagnostics"].empty());
}

TEST(LspServer, RangesInUtf16AfterAstralCharacters) {
    // the joint name holds 😀 (4 bytes, 1 code point, 2 UTF-16 units)
    std::string text = "hal 1\nrate 120\naction a\n  \"\xF0\x9F\x98\x80\".rx 0 | B 10f +1  Y 10f -1\nend\n";
    Client c;
    c.initialize();
    c.open("file:///tmp/astral.hal", text);
    std::optional<json> got = Client::diagnostics_for(c.received(), "file:///tmp/astral.hal");
    ASSERT_TRUE(got);
    ASSERT_EQ((*got)["diagnostics"].size(), 1u);
    const json& d = (*got)["diagnostics"][0];
    EXPECT_EQ(d["code"], "E041");
    // "  "😀".rx 0 | B 10f +1  " is 23 code points before Y, 24 units
    EXPECT_EQ(d["range"]["start"]["line"], 3);
    EXPECT_EQ(d["range"]["start"]["character"], 24);
    EXPECT_EQ(d["range"]["end"]["character"], 25);
}

TEST(LspServer, ImportsAreCheckedFromOpenDocuments) {
    // sequence.hal imports walk.hal: it reads walk.hal's text from the
    // editor while walk.hal is open, from disk otherwise, and is checked
    // again when walk.hal changes.
    Client c;
    c.initialize();
    std::string sequence = read_example("sequence.hal");
    c.open(example_uri("sequence.hal"), sequence);
    std::optional<json> got = Client::diagnostics_for(c.received(), example_uri("sequence.hal"));
    ASSERT_TRUE(got);
    EXPECT_TRUE((*got)["diagnostics"].empty()) << (*got).dump();

    std::string walk = read_example("walk.hal");
    walk.replace(walk.find("play posture"), 12, "play postur");
    c.open(example_uri("walk.hal"), walk);
    std::vector<json> out = c.received();
    got = Client::diagnostics_for(out, example_uri("walk.hal"));
    ASSERT_TRUE(got);
    ASSERT_EQ((*got)["diagnostics"].size(), 1u);
    EXPECT_EQ((*got)["diagnostics"][0]["code"], "E085");
    // sequence.hal, checked again, reads the open walk.hal: its E085 is
    // walk.hal's own (not published twice), sequence.hal has none
    got = Client::diagnostics_for(out, example_uri("sequence.hal"));
    ASSERT_TRUE(got);
    EXPECT_TRUE((*got)["diagnostics"].empty());
    // walk.hal's action renamed (an unsaved change): sequence.hal cannot play walk
    std::size_t at = walk.find("action walk") + 11;
    Position p = position_at(walk, at);
    c.notify("textDocument/didChange",
             {{"textDocument", {{"uri", example_uri("walk.hal")}, {"version", 2}}},
              {"contentChanges", json::array({{{"range", {{"start", {{"line", p.line}, {"character", p.character}}},
                                                          {"end", {{"line", p.line}, {"character", p.character}}}}},
                                               {"text", "s"}}})}});
    out = c.received();
    got = Client::diagnostics_for(out, example_uri("sequence.hal"));
    ASSERT_TRUE(got);
    ASSERT_EQ((*got)["diagnostics"].size(), 1u);
    EXPECT_EQ((*got)["diagnostics"][0]["code"], "E085");
    EXPECT_EQ((*got)["diagnostics"][0]["range"]["start"]["line"], position_at(sequence, sequence.find("play walk")).line);
    // closed: sequence.hal reads walk.hal from disk again
    c.notify("textDocument/didClose", {{"textDocument", {{"uri", example_uri("walk.hal")}}}});
    got = Client::diagnostics_for(c.received(), example_uri("sequence.hal"));
    ASSERT_TRUE(got);
    EXPECT_TRUE((*got)["diagnostics"].empty());
}

std::vector<std::string> labels_at(const std::string& text, const std::string& line_start, const std::string& marker,
                                   const SkeletonChannels* skeleton = nullptr) {
    std::size_t line = text.find(line_start);
    std::size_t at = text.find(marker, line) + marker.size();
    json items = completion_items(text, position_at(text, at), skeleton, {"walk", "stand"});
    std::vector<std::string> labels;
    for (const json& i : items) labels.push_back(i["label"]);
    std::sort(labels.begin(), labels.end());
    return labels;
}

using Labels = std::vector<std::string>;

TEST(LspCompletion, KinetemesFollowTheTransitionRules) {
    std::string v1 = "hal 1\nrate 120\naction a\n  J.rx 0 | B 10f +1  G 10f +1  \n  | \nend\n";
    EXPECT_EQ(labels_at(v1, "  J.rx", "+1  G 10f +1  "), (Labels{"B", "R"}));
    EXPECT_EQ(labels_at(v1, "  J.rx", "| "), (Labels{"B", "G", "R", "Y"}));  // first atom: any
    EXPECT_EQ(labels_at(v1, "  J.rx", "| B 10f "), Labels{});                // a number goes here
    EXPECT_EQ(labels_at(v1, "  | ", "| "), (Labels{"B", "R"}));              // continuation: after the track's G
    std::string v2 = "hal 2\nrate 120\naction a\n  J.rx 0 | B 10f +1  G 10f +1  H 5f  \n  K.rx : RYB\nend\n";
    EXPECT_EQ(labels_at(v2, "  J.rx", "+1  G 10f +1  "), (Labels{"B", "H", "R"}));
    EXPECT_EQ(labels_at(v2, "  J.rx", "H 5f  "), (Labels{"B", "R"}));
    EXPECT_EQ(labels_at(v2, "  K.rx", ": RYB"), (Labels{"RYBG"}));
    std::string comment = "hal 1\nrate 120\naction a\n  J.rx 0 | B 10f +1  # G 10f +1  \nend\n";
    EXPECT_EQ(labels_at(comment, "  J.rx", "G 10f +1  "), Labels{});
}

TEST(LspCompletion, KeywordsJointsAndChannels) {
    SkeletonChannels skeleton{{"Hips", {"Xposition", "Zrotation"}}, {"LeftHip", {"Zrotation", "Xrotation"}}};
    std::string text = "hal 2\nrate 120\n\naction a\n  \n  LeftHip.\n  play \nend\n";
    EXPECT_EQ(labels_at(text, "rate 120\n", "\n"), (Labels{"action", "hal", "import", "meta", "pair", "rate", "skeleton"}));
    EXPECT_EQ(labels_at(text, "action a\n", "\n  ", &skeleton),
              (Labels{"Hips", "LeftHip", "duration", "end", "play", "then"}));
    EXPECT_EQ(labels_at(text, "action a\n", "\n  "), (Labels{"duration", "end", "play", "then"}));  // no skeleton
    EXPECT_EQ(labels_at(text, "  LeftHip.", "LeftHip.", &skeleton), (Labels{"Xrotation", "Zrotation"}));
    EXPECT_EQ(labels_at(text, "  play ", "play "), (Labels{"hold", "stand", "transition", "walk"}));
}

TEST(LspServer, FormattingIsHalFmt) {
    Client c;
    c.initialize();
    std::string messy = "hal 1\nrate   120\n\n\naction a   # x\n J.rx 0 |   B 10f +1   G 10f +1\n   K.rx = 2\nend";
    c.open("file:///tmp/messy.hal", messy);
    json r = c.request("textDocument/formatting", {{"textDocument", {{"uri", "file:///tmp/messy.hal"}}},
                                                   {"options", {{"tabSize", 2}, {"insertSpaces", true}}}});
    SourceFile file("messy.hal", messy);
    Diagnostics d;
    std::string want = format(parse(file, d));
    ASSERT_EQ(r["result"].size(), 1u);
    EXPECT_EQ(r["result"][0]["newText"], want);
    EXPECT_EQ(r["result"][0]["range"]["start"], json({{"line", 0}, {"character", 0}}));
    EXPECT_EQ(r["result"][0]["range"]["end"], json({{"line", 7}, {"character", 3}}));
    // canonical already: no edits; not parsing: null
    c.open("file:///tmp/canonical.hal", want);
    EXPECT_EQ(c.request("textDocument/formatting", {{"textDocument", {{"uri", "file:///tmp/canonical.hal"}}}})["result"],
              json::array());
    c.open("file:///tmp/broken.hal", "hal 1\nrate fast\n");
    EXPECT_TRUE(
        c.request("textDocument/formatting", {{"textDocument", {{"uri", "file:///tmp/broken.hal"}}}})["result"].is_null());
}

TEST(LspServer, RandomEditsNeverStopIt) {
    // 2,000 random incremental edits of an example, each followed by a
    // request: every request gets its reply, every change its diagnostics.
    Client c;
    c.initialize();
    std::string uri = example_uri("squat.hal");
    c.open(uri, read_example("squat.hal"));
    c.received();
    std::mt19937 random(17);
    const std::vector<std::string> alphabet = {"B", "G", "R", "Y", "H", " ", "|", ".", ":", "#", "\"", "=", "+", "-",
                                               "0", "1", "7", "f", "s", "\n", "a", "\t", "\xC3\xA9", "\xF0\x9F\x98\x80"};
    int answered = 0, published = 0;
    const int edits = 2000;
    for (int k = 0; k < edits; ++k) {
        std::uint32_t line = random() % 60, end_line = line + random() % 2;
        std::string insert;
        for (std::size_t n = random() % 6; n > 0; --n) insert += alphabet[random() % alphabet.size()];
        json change = {{"range", {{"start", {{"line", line}, {"character", random() % 50}}},
                                  {"end", {{"line", end_line}, {"character", random() % 50}}}}},
                       {"text", insert}};
        c.notify("textDocument/didChange",
                 {{"textDocument", {{"uri", uri}, {"version", k + 2}}}, {"contentChanges", json::array({change})}});
        std::vector<json> notes;
        const char* method = k % 2 ? "textDocument/completion" : "textDocument/formatting";
        json r = c.request(method, {{"textDocument", {{"uri", uri}}}, {"position", change["range"]["start"]}}, &notes);
        answered += r.contains("result");
        std::optional<json> d = Client::diagnostics_for(notes, uri);
        published += d && (*d)["version"] == k + 2;
    }
    EXPECT_EQ(answered, edits);
    EXPECT_EQ(published, edits);
}

TEST(LspServer, HoverOnAKineteme) {
    Client c;
    c.initialize();
    std::string text = "hal 2\nrate 120\naction a\n  J.rx -30.0 | B 26f +15.0  G 0.5s +25.0  H 6f  R 6ms -1\n"
                       "  K.rx : RYB\nend\n";
    c.open("file:///tmp/hover.hal", text);
    auto hover = [&](std::uint32_t line, std::uint32_t character) {
        return c.request("textDocument/hover", {{"textDocument", {{"uri", "file:///tmp/hover.hal"}}},
                                                {"position", {{"line", line}, {"character", character}}}})["result"];
    };
    json g = hover(3, 28);  // on G
    EXPECT_EQ(g["contents"]["value"],
              "**G** — velocity +, acceleration −: the angle rises, slower and slower\n\n"
              "atom 2 of J.rx: frame 26 (0.216667 s) → frame 86 (0.716667 s); value -15 → 10");
    EXPECT_EQ(g["range"], json({{"start", {{"line", 3}, {"character", 28}}}, {"end", {{"line", 3}, {"character", 29}}}}));
    EXPECT_EQ(hover(3, 42)["contents"]["value"],
              "**H** — velocity 0, acceleration 0: a hold\n\natom 3 of J.rx: frame 86 (0.716667 s) → frame 92 (0.766667 s); "
              "value 10 → 10");
    EXPECT_EQ(hover(3, 48)["contents"]["value"],
              "**R** — velocity −, acceleration −: the angle falls, faster and faster\n\natom 4 of J.rx: frame 92 "
              "(0.766667 s) → frame 92.72 (0.772667 s); value 10 → 9");
    EXPECT_EQ(hover(4, 10)["contents"]["value"],
              "**Y** — velocity −, acceleration +: the angle falls, slower and slower\n\nletter 2 of the word of K.rx");
    EXPECT_EQ(hover(3, 31)["contents"]["value"], "**0.5s** — 60 frames, 0.5 s at rate 120");  // a duration
    EXPECT_EQ(hover(3, 31)["range"],
              json({{"start", {{"line", 3}, {"character", 30}}}, {"end", {{"line", 3}, {"character", 34}}}}));
    EXPECT_EQ(hover(3, 50)["contents"]["value"], "**6ms** — 0.72 frames, 0.006 s at rate 120");
    EXPECT_EQ(hover(3, 3)["contents"]["value"], "**J.rx** — joint `J`, channel `rx`: a rotation, in degrees");
    EXPECT_EQ(hover(3, 3)["range"],
              json({{"start", {{"line", 3}, {"character", 2}}}, {"end", {{"line", 3}, {"character", 6}}}}));
    EXPECT_EQ(hover(4, 4)["contents"]["value"], "**K.rx** — joint `K`, channel `rx`: a rotation, in degrees");
    EXPECT_TRUE(hover(3, 36).is_null());  // on a displacement
    EXPECT_TRUE(hover(1, 1).is_null());
}

TEST(LspServer, HoverOnTimesOutsideAtoms) {
    Client c;
    c.initialize();
    std::string text = "hal 2\nrate 120\naction a\n  duration 2s\n  play b phase 66f speed 0.75 repeat 3\n"
                       "  then transition 0.4s\n  then hold 30f\n  then b duration 250ms amplitude 1.2 phase 0.5\nend\n";
    c.open("file:///tmp/times.hal", text);
    auto hover = [&](const std::string& line_start, const std::string& marker) {
        std::size_t at = text.find(marker, text.find(line_start));
        Position p = position_at(text, at);
        return c.request("textDocument/hover", {{"textDocument", {{"uri", "file:///tmp/times.hal"}}},
                                                {"position", {{"line", p.line}, {"character", p.character}}}})["result"];
    };
    EXPECT_EQ(hover("  duration", "2s")["contents"]["value"], "**2s** — 240 frames, 2 s at rate 120");
    EXPECT_EQ(hover("  duration", "2s")["range"],
              json({{"start", {{"line", 3}, {"character", 11}}}, {"end", {{"line", 3}, {"character", 13}}}}));
    EXPECT_EQ(hover("  play", "66f")["contents"]["value"], "**66f** — 66 frames, 0.55 s at rate 120");
    EXPECT_EQ(hover("  play", "0.75")["contents"]["value"],
              "**speed 0.75** — every duration of the part divided by 0.75: it lasts 1.33333 times as long");
    EXPECT_EQ(hover("  play", "3")["contents"]["value"], "**repeat 3** — the part 3 times");
    EXPECT_EQ(hover("  then transition", "0.4s")["contents"]["value"], "**0.4s** — 48 frames, 0.4 s at rate 120");
    EXPECT_EQ(hover("  then hold", "30f")["contents"]["value"], "**30f** — 30 frames, 0.25 s at rate 120");
    EXPECT_EQ(hover("  then b", "250ms")["contents"]["value"], "**250ms** — 30 frames, 0.25 s at rate 120");
    EXPECT_EQ(hover("  then b", "1.2")["contents"]["value"], "**amplitude 1.2** — every displacement of the part × 1.2");
    EXPECT_EQ(hover("  then b", "0.5")["contents"]["value"],
              "**phase 0.5** — start 0.5 of the way into the part's cycle (a time takes a unit: `phase 66f`)");
    EXPECT_TRUE(hover("  play", "phase").is_null());  // on the modifier's name
    EXPECT_TRUE(hover("  then transition", "transition").is_null());
    // no rate: frames only
    c.open("file:///tmp/norate.hal", "hal 2\naction a\n  duration 12f\nend\n");
    EXPECT_EQ(c.request("textDocument/hover", {{"textDocument", {{"uri", "file:///tmp/norate.hal"}}},
                                               {"position", {{"line", 2}, {"character", 12}}}})["result"]["contents"]["value"],
              "**12f** — 12 frames");
}

// A temporary folder of script files, removed at the end.
struct Folder {
    std::filesystem::path path;
    explicit Folder(const std::string& name) : path(std::filesystem::temp_directory_path() / name) {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~Folder() { std::filesystem::remove_all(path); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path / name, std::ios::binary) << text;
        return (path / name).string();
    }
};

TEST(LspServer, ReferencesAcrossImportingFiles) {
    // c.hal imports b.hal imports a.hal. a.hal defines step (played by its own
    // twice) and a local action; b.hal plays step and defines walk;
    // c.hal plays walk, and defines its own step (not a.hal's: c.hal does not see it).
    Folder folder("hal_lsp_references_test");
    const std::string a = "hal 2\nrate 120\naction step\n  J.rx 0 | B 10f +1  G 10f +1  R 10f -1  Y 10f -1\nend\n"
                          "action twice\n  play step\n  then step\nend\n";
    const std::string b = "hal 2\nrate 120\nimport \"a.hal\"\naction walk\n  play step\nend\n";
    const std::string c_text = "hal 2\nrate 120\nimport \"b.hal\"\naction run\n  play walk\n  then walk\nend\n"
                               "action step\n  K.rx 0 | B 10f +1  G 10f +1\nend\naction other\n  play step\nend\n";
    std::string a_uri = uri_of_path(folder.write("a.hal", a)), b_uri = uri_of_path(folder.write("b.hal", b)),
                c_uri = uri_of_path(folder.write("c.hal", c_text));
    Client c;
    c.initialize();
    c.open(a_uri, a);  // b.hal is not open: read from disk through c.hal's imports
    c.open(c_uri, c_text);
    std::vector<json> published = c.received();
    for (const std::string& uri : {a_uri, c_uri}) {
        std::optional<json> d = Client::diagnostics_for(published, uri);
        ASSERT_TRUE(d && (*d)["diagnostics"].empty()) << uri << ": " << (d ? d->dump() : "none");
    }
    auto references = [&](const std::string& uri, std::uint32_t line, std::uint32_t character, bool declaration) {
        return c.request("textDocument/references", {{"textDocument", {{"uri", uri}}},
                                                     {"position", {{"line", line}, {"character", character}}},
                                                     {"context", {{"includeDeclaration", declaration}}}})["result"];
    };
    auto at = [](const std::string& uri, std::uint32_t line, std::uint32_t character, std::uint32_t length) {
        return json({{"uri", uri},
                     {"range", {{"start", {{"line", line}, {"character", character}}},
                                {"end", {{"line", line}, {"character", character + length}}}}}});
    };
    // on a.hal's "action step": its own plays and b.hal's, never c.hal's own step
    json want = json::array({at(a_uri, 2, 7, 4), at(a_uri, 6, 7, 4), at(a_uri, 7, 7, 4), at(b_uri, 4, 7, 4)});
    EXPECT_EQ(references(a_uri, 2, 8, true), want);
    want.erase(0);
    EXPECT_EQ(references(a_uri, 6, 8, false), want);  // from a play, without the declaration
    // on c.hal's "play walk": its two plays and b.hal's action line
    EXPECT_EQ(references(c_uri, 4, 8, true),
              json::array({at(b_uri, 3, 7, 4), at(c_uri, 4, 7, 4), at(c_uri, 5, 7, 4)}));
    // c.hal's own step: its action line and its play
    EXPECT_EQ(references(c_uri, 11, 8, true), json::array({at(c_uri, 7, 7, 4), at(c_uri, 11, 7, 4)}));
    // c.hal closed: a.hal alone knows of no importer
    c.notify("textDocument/didClose", {{"textDocument", {{"uri", c_uri}}}});
    EXPECT_EQ(references(a_uri, 2, 8, true), json::array({at(a_uri, 2, 7, 4), at(a_uri, 6, 7, 4), at(a_uri, 7, 7, 4)}));
}

TEST(LspServer, SymbolsDefinitionsReferences) {
    Client c;
    c.initialize();
    std::string uri = example_uri("sequence.hal");
    std::string text = read_example("sequence.hal");
    c.open(uri, text);
    // the first "play walk" of sequence.hal: walk is defined in walk.hal
    std::size_t play = text.find("play walk");
    ASSERT_NE(play, std::string::npos);
    Position at = position_at(text, play + 6);
    json where = {{"textDocument", {{"uri", uri}}}, {"position", {{"line", at.line}, {"character", at.character}}}};
    json def = c.request("textDocument/definition", where)["result"];
    ASSERT_EQ(def.size(), 1u);
    EXPECT_EQ(def[0]["uri"], example_uri("walk.hal"));
    std::string walk = read_example("walk.hal");
    Position walk_at = position_at(walk, walk.find("action walk") + 7);
    EXPECT_EQ(def[0]["range"]["start"], json({{"line", walk_at.line}, {"character", walk_at.character}}));
    EXPECT_EQ(def[0]["range"]["end"], json({{"line", walk_at.line}, {"character", walk_at.character + 4}}));
    // on an import line's path: the file
    Position import_at = position_at(text, text.find("import \"jump.hal\"") + 9);
    json on_import = c.request("textDocument/definition",
                               {{"textDocument", {{"uri", uri}}},
                                {"position", {{"line", import_at.line}, {"character", import_at.character}}}})["result"];
    ASSERT_EQ(on_import.size(), 1u);
    EXPECT_EQ(on_import[0]["uri"], example_uri("jump.hal"));
    EXPECT_EQ(on_import[0]["range"]["start"], json({{"line", 0}, {"character", 0}}));
    // references: sequence.hal plays walk once; with the declaration, walk.hal's action line
    where["context"] = {{"includeDeclaration", true}};
    json refs = c.request("textDocument/references", where)["result"];
    ASSERT_EQ(refs.size(), 2u);
    Position name = position_at(text, play + 5);
    EXPECT_EQ(refs[0]["uri"], uri);
    EXPECT_EQ(refs[0]["range"]["start"], json({{"line", name.line}, {"character", name.character}}));
    EXPECT_EQ(refs[1]["uri"], example_uri("walk.hal"));
    EXPECT_EQ(refs[1]["range"], def[0]["range"]);
    // symbols: every action, with its tracks
    json symbols = c.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}})["result"];
    std::size_t actions = 0;
    for (std::size_t k = text.find("\naction "); k != std::string::npos; k = text.find("\naction ", k + 1)) ++actions;
    EXPECT_EQ(symbols.size(), actions);
    EXPECT_EQ(symbols[0]["name"], "sequence");
    EXPECT_EQ(symbols[0]["kind"], 12);
    // a local action: defined and referenced in one file
    std::string local = "hal 2\nrate 120\naction a\n  play b\n  then b\nend\naction b\n  J.rx 0 | B 10f +1  G 10f +1\nend\n";
    c.open("file:///tmp/local.hal", local);
    json on_b = {{"textDocument", {{"uri", "file:///tmp/local.hal"}}}, {"position", {{"line", 4}, {"character", 8}}}};
    def = c.request("textDocument/definition", on_b)["result"];
    ASSERT_EQ(def.size(), 1u);
    EXPECT_EQ(def[0]["range"]["start"], json({{"line", 6}, {"character", 7}}));
    on_b["context"] = {{"includeDeclaration", true}};
    refs = c.request("textDocument/references", on_b)["result"];
    ASSERT_EQ(refs.size(), 3u);
    EXPECT_EQ(refs[0]["range"]["start"], json({{"line", 3}, {"character", 7}}));
    EXPECT_EQ(refs[1]["range"]["start"], json({{"line", 4}, {"character", 7}}));
    EXPECT_EQ(refs[2]["range"]["start"], json({{"line", 6}, {"character", 7}}));
    symbols = c.request("textDocument/documentSymbol", {{"textDocument", {{"uri", "file:///tmp/local.hal"}}}})["result"];
    ASSERT_EQ(symbols.size(), 2u);
    EXPECT_EQ(symbols[1]["name"], "b");
    EXPECT_EQ(symbols[1]["range"], json({{"start", {{"line", 6}, {"character", 0}}}, {"end", {{"line", 8}, {"character", 3}}}}));
    ASSERT_EQ(symbols[1]["children"].size(), 1u);
    EXPECT_EQ(symbols[1]["children"][0]["name"], "J.rx");
    EXPECT_TRUE(c.request("textDocument/definition", {{"textDocument", {{"uri", "file:///tmp/local.hal"}}},
                                                      {"position", {{"line", 0}, {"character", 1}}}})["result"]
                    .is_null());
}

TEST(LspHover, WhatAPositiveValueDoesByForwardKinematics) {
    // examples/skeletons/humanoid.bvh: Y up, facing +Z, the character's left at +X
    // (walk.hal: a positive hip Xrotation swings the leg backwards, a positive
    // LeftHip.Zrotation outwards)
    std::string why;
    std::optional<runtime::Skeleton> s = cli::load_skeleton(std::string(HAL_EXAMPLES_DIR) + "/skeletons/humanoid.bvh", why);
    ASSERT_TRUE(s) << why;
    EXPECT_EQ(limb_motion(*s, "LeftHip", "Xrotation"), "a positive value moves LeftKnee toward −Z (backwards) at the rest pose");
    EXPECT_EQ(limb_motion(*s, "LeftHip", "Zrotation"),
              "a positive value moves LeftKnee toward +X (outwards, to the left) at the rest pose");
    EXPECT_EQ(limb_motion(*s, "LeftHip", "Yrotation"), "a positive value turns LeftHip's bone about itself");
    EXPECT_EQ(limb_motion(*s, "Hips", "Xposition"), "a positive value moves Hips toward +X");
    EXPECT_EQ(limb_motion(*s, "LeftHip", "Xposition"), "");  // not one of its channels
    EXPECT_EQ(limb_motion(*s, "Nose", "Xrotation"), "");

    Client c;
    c.initialize();
    std::string uri = example_uri("walk.hal");
    std::string text = read_example("walk.hal");
    c.open(uri, text);
    Position at = position_at(text, text.find("  LeftHip.Zrotation") + 3);
    json h = c.request("textDocument/hover", {{"textDocument", {{"uri", uri}}},
                                              {"position", {{"line", at.line}, {"character", at.character}}}})["result"];
    EXPECT_EQ(h["contents"]["value"],
              "**LeftHip.Zrotation** — joint `LeftHip`, channel `Zrotation`: a rotation, in degrees\n\n"
              "a positive value moves LeftKnee toward +X (outwards, to the left) at the rest pose");
}

TEST(LspServer, ShutdownThenExit) {
    std::stringstream in, out;
    auto frame = [&](const json& m) { write_message(in, m.dump()); };
    frame({{"jsonrpc", "2.0"}, {"id", 1}, {"method", "initialize"}, {"params", {{"capabilities", json::object()}}}});
    frame({{"jsonrpc", "2.0"}, {"id", 2}, {"method", "shutdown"}});
    frame({{"jsonrpc", "2.0"}, {"id", 3}, {"method", "textDocument/completion"}, {"params", json::object()}});
    frame({{"jsonrpc", "2.0"}, {"method", "exit"}});
    frame({{"jsonrpc", "2.0"}, {"id", 4}, {"method", "shutdown"}});  // never read
    EXPECT_EQ(serve(in, out), 0);
    std::vector<json> replies;
    std::string body;
    while (read_message(out, body) == ReadStatus::message) replies.push_back(json::parse(body));
    ASSERT_EQ(replies.size(), 3u);
    EXPECT_TRUE(replies[1]["result"].is_null());
    EXPECT_EQ(replies[2]["error"]["code"], -32600);  // after shutdown

    std::stringstream in2("Content-Length: 33\r\n\r\n{\"jsonrpc\":\"2.0\",\"method\":\"exit\"}"), out2;
    EXPECT_EQ(serve(in2, out2), 1);  // exit without shutdown
    std::stringstream in3, out3;
    EXPECT_EQ(serve(in3, out3), 1);  // the input ends
}

}  // namespace
}  // namespace hal::lsp
