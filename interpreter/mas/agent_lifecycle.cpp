// The agents' lifecycle in a running MAS: adding one (the --max-agents limit), Jason's
// .create_agent (sources only from the project folder and library paths), .clone and .kill_agent.
#include <filesystem>

#include "mas/remote_agents.h"
#include "mas/runtime.h"
#include "syntax/diagnostics.h"
#include "syntax/parse.h"

namespace teamd {

namespace {

Error max_agents_error(const std::string& name, std::size_t agents) {
  return Error{"cannot create agent " + name + ": the MAS has " + std::to_string(agents) +
               " agents, its limit (--max-agents)"};
}

}  // namespace

Expected<Agent*> Runtime::add_agent(const std::string& name, const AgentProgram& program,
                                    const std::string& url, const AgentSettings* settings) {
  auto plans = Agent::labelled_plans(program, url);
  if (!plans) return Error{"agent " + name + ": " + plans.error().message};
  return add_agent(name, program, url, settings, *plans);
}

Expected<Agent*> Runtime::add_agent(const std::string& name, const AgentProgram& program,
                                    const std::string& url, const AgentSettings* settings,
                                    const std::vector<PlanPtr>& labelled_plans) {
  auto agent = std::make_unique<Agent>(name, *this, actions_,
                                       settings ? *settings : options_.agent_settings);
  if (auto loaded = agent->load(program, url, labelled_plans); !loaded)
    return Error{"agent " + name + ": " + loaded.error().message};
  Agent* raw = agent.get();
  std::unique_lock lock(agents_mutex_);
  if (by_name_.count(raw->name_atom())) return Error{"there already is an agent named " + name};
  // Checked again under the exclusive lock: two agents creating at once both passed the
  // early check in create_agent and the MAS grew to 301 of 300.
  if (agents_.size() >= options_.max_agents) return max_agents_error(name, agents_.size());
  by_name_[raw->name_atom()] = raw;
  agents_.push_back(std::move(agent));
  return raw;
}

Expected<std::string> Runtime::create_agent(const std::string& name, const std::string& source,
                                            const Agent& creator) {
  (void)creator;
  return create_agent(name, source);
}

Expected<std::string> Runtime::create_agent(const std::string& name, const std::string& source) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // `teamd x.mas2j`: the folder of a bare file name is "." (absolute("") is an error).
  const fs::path project_folder = fs::path(project_.file).parent_path();
  const fs::path project_dir = project_.file.empty() || project_folder.empty()
                                   ? fs::current_path(ec)
                                   : fs::absolute(project_folder, ec);
  fs::path path(source);
  if (path.is_relative()) {
    path = project_dir / path;
    // Not in the project's folder: along the aslSourcePath, as Jason finds sources
    // (its test suite creates "mock_agent.asl" of src/test/jason/inc).
    for (const std::string& dir : project_.asl_source_paths) {
      if (fs::exists(path, ec)) break;
      const fs::path candidate =
          fs::path(dir).is_absolute() ? fs::path(dir) / source : project_dir / dir / source;
      if (fs::exists(candidate, ec)) path = candidate;
    }
  }
  // The source a message may have chosen is read only from the project's folder (the
  // current directory when there is no project file) or a library path.
  const fs::path wanted = fs::weakly_canonical(path, ec);
  auto inside = [&](const fs::path& root_in) {
    std::error_code root_ec;
    const fs::path root = fs::weakly_canonical(root_in, root_ec);
    if (root_ec || root.empty()) return false;
    auto r = root.begin(), w = wanted.begin();
    for (; r != root.end() && !r->empty(); ++r, ++w)
      if (w == wanted.end() || *r != *w) return false;
    return true;
  };
  bool allowed = !ec && inside(project_dir);
  for (const std::string& library : options_.library_paths)
    allowed = allowed || (!ec && inside(library));
  if (!allowed)
    return Error{"cannot create agent " + name + " from " + source +
                 ": the source is outside the project folder and the library paths"};
  {
    std::shared_lock lock(agents_mutex_);
    if (agents_.size() >= options_.max_agents)  // a fork bomb ends here, before its parse
      return max_agents_error(name, agents_.size());
  }
  ParseOptions parse_options;
  parse_options.library_paths = project_.asl_source_paths;
  for (const std::string& dir : options_.library_paths) parse_options.library_paths.push_back(dir);
  parse_options.warn_singletons = false;
  // Its includes obey the same restriction (an absolute include was read and its first
  // line echoed in the error message).
  parse_options.allowed_roots = options_.library_paths;
  parse_options.allowed_roots.push_back(project_dir.string());
  auto parsed = parse_agent_file(path.string(), parse_options);
  if (!parsed.ok()) return Error{format_errors(parsed.diagnostics)};
  // The free name is taken under the agents' lock only in add_agent: two agents creating
  // at once may pick the same one, and the second tries the next ("there already is an agent
  // named fork8" failed a step of a fork bomb).
  // Jason's getNewAgentName: bob, then bob_1, bob_2, ...
  std::string unique = name;
  for (int i = 1;; ++i) {
    while (find_agent(unique)) unique = name + "_" + std::to_string(i++);
    auto added = add_agent(unique, *parsed.value, "file:" + source);
    if (!added) {
      if (find_agent(unique)) continue;
      std::shared_lock lock(agents_mutex_);
      if (agents_.size() >= options_.max_agents) return max_agents_error(name, agents_.size());
      return added.error();
    }
    if (!stopping_) schedule(**added);
    if (remote_) remote_->local_agents_changed();
    return unique;
  }
}

// Jason's clone: the belief base and the plan library are copied (plans are immutable and
// shared), the circumstance is not; the clone starts with nothing to do but what it gets.
Expected<std::string> Runtime::clone_agent(const Agent& source, const std::string& name) {
  std::string unique = name;
  for (int i = 2; find_agent(unique); ++i) unique = name + std::to_string(i);
  Agent& from = const_cast<Agent&>(source);  // read only: the caller's own agent, on its thread
  const AgentSettings settings = from.settings();
  auto added = add_agent(unique, AgentProgram{}, "", &settings, from.plans().all());
  if (!added) return added.error();
  for (const BeliefPtr& b : from.beliefs().all()) {
    if (b->is_rule())
      (*added)->beliefs().add_rule(Clause{b->literal, b->body, b->var_count, {}});
    else
      (*added)->beliefs().add(b->literal, BeliefBase::Where::back);
  }
  if (!stopping_) schedule(**added);
  return unique;
}

bool Runtime::kill_agent(const std::string& name) {
  Agent* agent = find_agent(name);
  if (!agent) return remote_ && remote_->kill(name, "");
  directory_.forget(name);
  agent->post_task([](Agent& a) { a.stop(); });
  schedule(*agent);
  {
    std::unique_lock lock(agents_mutex_);
    by_name_.erase(agent->name_atom());
  }
  if (remote_) remote_->local_agents_changed();
  return true;
}

}  // namespace teamd
