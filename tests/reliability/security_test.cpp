// Security: teamd opens no listening socket unless asked; plans from other agents only from
// trusted sources when an agent says so; .create_agent reads only inside the project folder
// and the library paths, whatever a message asks.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "mas_fixture.h"

namespace teamd::reliability {
namespace {

namespace fs = std::filesystem;

// Inodes of the TCP sockets in LISTEN state and of every bound UDP socket on this host.
std::set<std::string> listening_inodes() {
  std::set<std::string> inodes;
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6", "/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    const bool tcp = std::string(table).find("tcp") != std::string::npos;
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string sl, local, remote, state, queues, timer, retransmits, uid, timeout, inode;
      fields >> sl >> local >> remote >> state >> queues >> timer >> retransmits >> uid >>
          timeout >> inode;
      if (!tcp || state == "0A") inodes.insert(inode);
    }
  }
  return inodes;
}

// The listening inet sockets among the process's file descriptors.
std::vector<std::string> listening_sockets_of(pid_t pid) {
  const std::set<std::string> listening = listening_inodes();
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& fd : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    std::error_code link_ec;
    const std::string target = fs::read_symlink(fd.path(), link_ec).string();
    if (target.rfind("socket:[", 0) != 0) continue;
    const std::string inode = target.substr(8, target.size() - 9);
    if (listening.count(inode)) found.push_back(target);
  }
  return found;
}

std::string shell_output(const std::string& command) {
  std::string out;
  if (FILE* p = ::popen(command.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

TEST(Listening, teamd_running_a_mas_listens_on_no_port) {
  ProjectDir dir("ports");
  dir.write("a.asl", "!w.\n+!w <- .print(up); .wait(4000); .send(b, tell, done).\n");
  dir.write("b.asl", "+done <- .stopMAS.\n");
  const std::string project = dir.write("p.mas2j", "MAS p { agents: a; b; }\n");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::execl(TEAMD_BINARY, TEAMD_BINARY, project.c_str(), "--max-time", "30",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const std::vector<std::string> sockets = listening_sockets_of(pid);
  EXPECT_TRUE(sockets.empty()) << "teamd listens: " << sockets.front();
  // The same with ss(8), when the machine has it.
  if (std::system("command -v ss >/dev/null 2>&1") == 0) {
    const std::string ss = shell_output("ss -ltnup 2>/dev/null");
    EXPECT_EQ(ss.find("pid=" + std::to_string(pid) + ","), std::string::npos) << ss;
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

// boss teaches a plan to every worker, then asks each to use it.
constexpr const char* boss =
    "!teach.\n"
    "+!teach <- .send([w1, w2, w3], tellHow, \"+!hi <- .print(learned_hi).\");\n"
    "  .wait(100); .send([w1, w2, w3], achieve, hi).\n";
constexpr const char* worker = "-!hi <- .print(cannot_hi).\n";

TEST(PlanTrust, plans_from_option_limits_tellHow_to_trusted_sources) {
  ProjectDir dir("trust");
  dir.write("boss.asl", boss);
  dir.write("worker.asl", worker);
  const std::string project =
      dir.write("p.mas2j",
                "MAS p { agents: boss; w1 worker.asl [plans_from=\"none\"];\n"
                "  w2 worker.asl [trusted_plan_sources=\"boss, w1\"]; w3 worker.asl; }\n");
  const MasRun run = run_project(project);
  EXPECT_EQ(run.status, 0) << run.text();
  EXPECT_TRUE(run.has("[w1] refused plans from boss (tellHow): not a trusted plan source"))
      << run.text();
  EXPECT_TRUE(run.has("[w1] cannot_hi")) << run.text();
  EXPECT_TRUE(run.has("[w2] learned_hi")) << run.text();
  EXPECT_TRUE(run.has("[w3] learned_hi")) << run.text();
  EXPECT_FALSE(run.has("[w2] refused")) << run.text();
}

TEST(PlanTrust, untrusted_senders_plans_are_refused_also_through_add_plan) {
  ProjectDir dir("trust-add-plan");
  dir.write("boss.asl",
            "!go.\n+!go <- .send(w, achieve, learn(\"+!hi <- .print(learned_hi).\")).\n");
  // A worker that stores plans it is sent, under the sender's name.
  dir.write("w.asl",
            "+!learn(P)[source(A)] <- .add_plan(P, A); !hi.\n"
            "-!learn(_)[error(E), error_msg(M)] <- .print(E, \": \", M).\n");
  const std::string project =
      dir.write("p.mas2j", "MAS p { agents: boss; w [plans_from=\"none\"]; }\n");
  const MasRun run = run_project(project);
  EXPECT_TRUE(run.has("[w] refused plans from boss (.add_plan): not a trusted plan source"))
      << run.text();
  EXPECT_TRUE(run.has("[w] plan_refused: plans from boss are not trusted")) << run.text();
  EXPECT_FALSE(run.has("learned_hi")) << run.text();
}

TEST(PlanTrust, askHow_answers_are_plans_from_the_answerer) {
  ProjectDir dir("trust-askhow");
  dir.write("teacher.asl", "+!hi <- .print(learned_hi).\n");
  dir.write("pupil.asl",
            "!go.\n+!go <- .send(teacher, askHow, \"+!hi\"); .wait(200); !hi.\n"
            "-!go <- .print(cannot_hi).\n");
  dir.write("p.mas2j", "MAS p { agents: teacher; pupil [plans_from=\"none\"]; }\n");
  dir.write("q.mas2j", "MAS q { agents: teacher; pupil [plans_from=\"teacher\"]; }\n");
  const MasRun refused = run_project((dir.path() / "p.mas2j").string());
  EXPECT_TRUE(refused.has("[pupil] refused plans from teacher (tellHow)")) << refused.text();
  EXPECT_TRUE(refused.has("[pupil] cannot_hi")) << refused.text();
  const MasRun trusted = run_project((dir.path() / "q.mas2j").string());
  EXPECT_TRUE(trusted.has("[pupil] learned_hi")) << trusted.text();
}

TEST(FileAccess, create_agent_reads_only_inside_the_project_and_library_paths) {
  ProjectDir outside("outside");
  const std::string stranger =
      outside.write("stranger.asl", "!s.\n+!s <- .print(stranger_runs).\n");
  ProjectDir dir("create-agent");
  dir.write("sub/friend.asl", "!s.\n+!s <- .print(friend_runs).\n");
  // `factory` creates whatever agent source a message names.
  dir.write("factory.asl",
            "+!make(F)[source(A)] <- .create_agent(made, F).\n"
            "-!make(F)[error_msg(M)] <- .print(\"refused \", F); .print(M).\n");
  dir.write("evil.asl",
            std::string("!go.\n+!go <- .send(factory, achieve, make(\"/etc/passwd\"));\n") +
                "  .send(factory, achieve, make(\"../" + outside.path().filename().string() +
                "/stranger.asl\"));\n  .send(factory, achieve, make(\"" + stranger + "\"));\n" +
                "  .send(factory, achieve, make(\"sub/friend.asl\")).\n");
  const std::string project = dir.write("p.mas2j", "MAS p { agents: factory; evil; }\n");
  const MasRun run = run_project(project);
  EXPECT_TRUE(run.has("refused /etc/passwd")) << run.text();
  EXPECT_TRUE(run.has("refused " + stranger)) << run.text();
  EXPECT_TRUE(run.has("/stranger.asl: the source is outside the project folder")) << run.text();
  EXPECT_FALSE(run.has("stranger_runs")) << run.text();
  EXPECT_FALSE(run.has("root:")) << "no line of /etc/passwd is echoed: " << run.text();
  EXPECT_TRUE(run.has("[made] friend_runs")) << run.text();
}

// Issue 14, defect 5: a file inside the project that includes a file outside it by an
// absolute path (or ../) was read, and its first line landed in the error message.
TEST(FileAccess, create_agent_includes_obey_the_folder_restriction_and_echo_nothing) {
  ProjectDir outside("outside-include");
  const std::string secret =
      outside.write("secret.asl", "SECRET_FIRST_LINE 42 ;;\n!s.\n+!s <- .print(secret_runs).\n");
  ProjectDir dir("create-agent-include");
  dir.write("absolute.asl", "{ include(\"" + secret + "\") }\n");
  dir.write("relative.asl",
            "{ include(\"../" + outside.path().filename().string() + "/secret.asl\") }\n");
  dir.write("factory.asl",
            "!go.\n"
            "+!go <- !make(\"absolute.asl\"); !make(\"relative.asl\").\n"
            "+!make(F) <- .create_agent(made, F).\n"
            "-!make(F)[error_msg(M)] <- .print(\"refused \", F, \": \", M).\n");
  const std::string project = dir.write("p.mas2j", "MAS p { agents: factory; }\n");
  const MasRun run = run_project(project);
  EXPECT_TRUE(run.has("refused absolute.asl: ")) << run.text();
  EXPECT_TRUE(run.has("refused relative.asl: ")) << run.text();
  EXPECT_TRUE(run.has("secret.asl': it is outside the project folder and the library paths"))
      << run.text();
  EXPECT_FALSE(run.has("SECRET_FIRST_LINE")) << "the outside file was read: " << run.text();
  EXPECT_FALSE(run.has("secret_runs")) << run.text();
}

}  // namespace
}  // namespace teamd::reliability
