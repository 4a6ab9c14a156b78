#include "splintr/slam/graphviz.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <set>
#include <sstream>

// GCC 12 reports a false -Wmaybe-uninitialized inside Boost's write_graphviz (boost::optional
// edge iterators); it is Boost's code, silenced for this file only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graphviz.hpp>

#include "common/errors.h"
#include "common/file.h"

extern char** environ;

namespace splintr::slam {
namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                    boost::property<boost::edge_index_t, int>>;

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string MapToDot(const SlamState& state) {
  const SlamMap& map = state.map;
  const Belief& b = state.belief;
  Graph g(static_cast<size_t>(map.size()));
  for (size_t i = 0; i < map.edges().size(); ++i) {
    boost::add_edge(static_cast<size_t>(map.edges()[i].from), static_cast<size_t>(map.edges()[i].to),
                    static_cast<int>(i), g);
  }
  // Which nodes carry which belief.
  std::set<int> candidates, ambiguous;
  for (const SllCandidate& c : b.candidates) {
    candidates.insert(c.candidate);
    candidates.insert(c.heads.begin(), c.heads.end());
  }
  if (b.behaviour == Behaviour::kAmbiguousPath) ambiguous.insert(b.look_ahead.begin(), b.look_ahead.end());

  auto node_writer = [&](std::ostream& out, size_t v) {
    const int id = static_cast<int>(v);
    const MapNode& n = map.node(id);
    out << "[label=\"" << id << "\"";
    if (id == b.current) {
      out << ", shape=diamond, style=filled, fillcolor=red";
    } else if (candidates.count(id)) {
      out << ", shape=diamond, style=filled, fillcolor=lightblue, color=blue";
    } else if (ambiguous.count(id)) {
      out << ", style=filled, fillcolor=orange";
    }
    out << ", tooltip=\"created at step " << n.created_step << ", " << n.absorbed_steps.size() << " visits\"";
    if (!n.thumbnail.empty()) out << ", thumbnail=\"" << Escape(n.thumbnail) << "\"";
    out << "]";
  };
  auto edge_writer = [&](std::ostream& out, Graph::edge_descriptor e) {
    const MapEdge& me = map.edges()[boost::get(boost::edge_index, g, e)];
    out << "[kind=" << EdgeKindName(me.kind);
    if (me.kind != EdgeKind::kTravel) out << ", style=dashed";
    out << "]";
  };
  // neato lays a topological loop out as a loop (dot would stack a long chain in a column).
  auto graph_writer = [](std::ostream& out) {
    out << "layout=neato;\noverlap=false;\nsplines=true;\nnode [shape=circle, fontsize=10];\n";
  };
  std::ostringstream dot;
  boost::write_graphviz(dot, g, node_writer, edge_writer, graph_writer);
  return dot.str();
}

#pragma GCC diagnostic pop

void WriteDot(const SlamState& state, const std::string& dot_path) { common::WriteFileAtomic(dot_path, MapToDot(state)); }

namespace {

// One `dot -Tformat [extra] dot_path -o tmp`; false when it could not start (errno-like
// message in *error) or did not exit 0 (its first stderr line in *error).
bool RunDot(const std::string& dot_path, const std::string& tmp, const std::string& format,
            const std::vector<std::string>& extra, bool* started, std::string* error) {
  std::vector<std::string> args = {"dot", "-T" + format};
  args.insert(args.end(), extra.begin(), extra.end());
  for (const std::string& a : {dot_path, std::string("-o"), tmp}) args.push_back(a);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // dot's own messages go to a file, and the first line into our error.
  const std::string err_path = tmp + ".stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "dot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  *started = spawned == 0;
  if (!*started) {
    std::remove(err_path.c_str());
    return false;
  }
  int status = 0;
  const bool ok = waitpid(pid, &status, 0) >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::string first_line;
  if (std::FILE* f = std::fopen(err_path.c_str(), "r")) {
    char buf[256];
    if (std::fgets(buf, sizeof(buf), f)) first_line = buf;
    std::fclose(f);
  }
  std::remove(err_path.c_str());
  if (!first_line.empty() && first_line.back() == '\n') first_line.pop_back();
  if (!ok && first_line.empty() && WIFSIGNALED(status)) first_line = "killed by signal " + std::to_string(WTERMSIG(status));
  *error = first_line;
  if (!ok) std::remove(tmp.c_str());
  return ok;
}

}  // namespace

void RenderDot(const std::string& dot_path, const std::string& out_path, const std::string& format) {
  // dot -Tsvg map.dot -o out.tmp, then rename into place.
  const std::string tmp = out_path + ".tmp." + std::to_string(::getpid());
  bool started = false;
  std::string error;
  if (!RunDot(dot_path, tmp, format, {}, &started, &error)) {
    if (!started) throw common::InputError(out_path, "", "", "cannot run Graphviz 'dot' (is graphviz installed?)");
    // Graphviz 2.43 (Debian 12) aborts in neato's spline router on some maps ("free():
    // invalid next size", found on a generated building's keypoint_only map): the same layout
    // with straight edges, said on stderr, before giving up.
    std::string retry_error;
    if (!RunDot(dot_path, tmp, format, {"-Gsplines=line"}, &started, &retry_error)) {
      throw common::InputError(dot_path, "", "", "Graphviz 'dot' failed to render " + format + (error.empty() ? "" : ": " + error));
    }
    std::fprintf(stderr, "splintr: warning: %s: Graphviz 'dot' failed with curved edges (%s); drawn with straight ones\n",
                 dot_path.c_str(), error.c_str());
  }
  if (std::rename(tmp.c_str(), out_path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw common::InputError(out_path, "", "", "cannot rename into place");
  }
}

}  // namespace splintr::slam
