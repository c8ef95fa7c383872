// .list_files(Folder[, Pattern], Files) (Jason's list_files.java): the files under Folder
// (recursively) whose name matches the Java regular expression Pattern (default ".*"), as
// strings Folder/.../name. Relative folders are the project's, as Jason runs in the project's
// folder. Agents read no file system outside the project folder: a folder outside it is an
// error. Each folder's entries are taken in name order (Java's order is the file system's).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "agent/action_context.h"
#include "stdlib/lists/java_regex.h"
#include "stdlib/misc/misc.h"
#include "stdlib/support/ia_support.h"

namespace teamd::stdlib {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxFiles = 100'000;  // a listing larger than this is an error

bool inside(const fs::path& root, const fs::path& wanted) {
  auto r = root.begin(), w = wanted.begin();
  for (; r != root.end() && !r->empty(); ++r, ++w)
    if (w == wanted.end() || *r != *w) return false;
  return true;
}

// Appends the matching files under `real` (named `shown` in the answer); false when the
// listing grows beyond kMaxFiles or the pattern is invalid.
bool list(const fs::path& real, const std::string& shown, const std::string& pattern,
          std::vector<Term>& out) {
  std::error_code ec;
  std::vector<fs::directory_entry> entries;
  for (fs::directory_iterator it(real, ec), end; !ec && it != end; it.increment(ec))
    entries.push_back(*it);
  std::sort(entries.begin(), entries.end(),
            [](const fs::directory_entry& a, const fs::directory_entry& b) {
              return a.path().filename() < b.path().filename();
            });
  for (const fs::directory_entry& entry : entries) {
    const std::string name = entry.path().filename().string();
    const std::string path =
        shown.empty() || shown.back() == '/' ? shown + name : shown + "/" + name;
    std::error_code type_ec;
    if (entry.is_regular_file(type_ec)) {
      auto matches = java_matches(name, pattern);
      if (!matches) return false;
      if (*matches) out.push_back(Term::string(path));
      if (out.size() > kMaxFiles) return false;
    } else if (entry.is_directory(type_ec) && !entry.is_symlink(type_ec)) {
      if (!list(entry.path(), path, pattern, out)) return false;
    }
  }
  return true;
}

IaResult list_files(IaCall& call) {
  if (auto error = check_arity(call, "list_files", 2, 3)) return std::move(*error);
  const Term folder = arg_value(call, 0);
  if (!folder.is_string()) return java_exception();  // Jason: a ClassCastException
  std::string pattern = ".*";
  if (call.arity() == 3) {
    const Term p = arg_value(call, 1);
    if (!p.is_string()) return java_exception();
    pattern = std::string(p.string_value());
  }
  std::error_code ec;
  const std::string project = call.agent().project_folder();
  const fs::path root =
      fs::weakly_canonical(project.empty() ? fs::current_path(ec) : fs::absolute(project, ec), ec);
  fs::path wanted(std::string(folder.string_value()));
  if (wanted.is_relative()) wanted = root / wanted;
  wanted = fs::weakly_canonical(wanted, ec);
  // A folder that does not exist has no files (Jason; its list_files test lists
  // /non/existing/folder).
  if (!ec && !fs::exists(wanted, ec))
    return truth(unify_value(call, Term::list({}), call.arity() - 1));
  if (ec || !inside(root, wanted))
    return jason_exception("list_files: the folder '" + std::string(folder.string_value()) +
                           "' is outside the project folder");
  std::vector<Term> files;
  if (!list(wanted, std::string(folder.string_value()), pattern, files))
    return jason_exception("list_files: invalid pattern '" + pattern + "' or more than " +
                           std::to_string(kMaxFiles) + " files");
  return truth(unify_value(call, Term::list(files), call.arity() - 1));
}

}  // namespace

void register_list_files(IaRegistry& registry) { registry.add(".list_files", list_files); }

}  // namespace teamd::stdlib
