#include "solver/critical/forked_evaluations.hpp"

#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/common/errors.hpp"
#include "solver/common/interrupt.hpp"
#include "solver/common/pipe_lines.hpp"
#include "solver/critical/critical_pressure.hpp"
#include "solver/critical/point_job.hpp"

namespace pcrit {

namespace {
// The child: one pressure decided as the bisection decides it, each evaluation a line, then "end".
[[noreturn]] void run_child(int fd, OutcomeEvaluator& evaluator, double dp_pa, const BisectionOptions& o, int threads) {
  omp_set_num_threads(threads);
  int code = 0;
  try {
    decide_pressure(evaluator, dp_pa, o, [fd](const Evaluation& ev) {
      write_line_or_exit(fd, nlohmann::json{{"evaluation", to_json(ev)}}.dump());
    });
    write_line_or_exit(fd, R"({"end":true})");
  } catch (const Interrupted&) {
    code = 130;
  } catch (const NumericalError& e) {
    write_line_or_exit(fd, nlohmann::json{{"numerical_error", {{"guard", e.guard()}, {"step", e.step()}, {"what", e.what()}}}}.dump());
    code = 3;
  } catch (const InputError& e) {
    write_line_or_exit(fd, nlohmann::json{{"input_error", e.what()}}.dump());
    code = 2;
  } catch (const std::exception& e) {
    write_line_or_exit(fd, nlohmann::json{{"error", e.what()}}.dump());
    code = 1;
  }
  ::close(fd);
  _exit(code);
}

std::string read_all(int fd) {
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
  }
  return text;
}

// NumericalError's message is "numerical failure: guard 'G' tripped at step N: detail".
std::string numerical_detail(const nlohmann::json& e) {
  const std::string what = e.at("what");
  const std::string prefix = "numerical failure: guard '" + e.at("guard").get<std::string>() + "' tripped at step " +
                             std::to_string(e.at("step").get<long>()) + ": ";
  return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}
}  // namespace

std::vector<std::vector<Evaluation>> evaluate_in_children(OutcomeEvaluator& evaluator, const std::vector<double>& dps_pa,
                                                          const BisectionOptions& options, int threads_per_child) {
  struct Child {
    pid_t pid = -1;
    int fd = -1;
  };
  std::vector<Child> children;
  for (double dp : dps_pa) {
    int p[2];
    if (::pipe(p) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
      ::close(p[0]);
      for (const Child& c : children) ::close(c.fd);  // the siblings' pipes stay the parent's
      run_child(p[1], evaluator, dp, options, threads_per_child);
    }
    ::close(p[1]);
    children.push_back({pid, p[0]});
  }
  // Read every child to its end (a pipe holds 64 kB; the lines are short), then reap them all.
  std::vector<std::vector<Evaluation>> out(dps_pa.size());
  std::vector<nlohmann::json> failures;
  bool interrupted = false;
  for (std::size_t k = 0; k < children.size(); ++k) {
    const std::string text = read_all(children[k].fd);
    ::close(children[k].fd);
    int status = 0;
    while (::waitpid(children[k].pid, &status, 0) < 0 && errno == EINTR) {
    }
    bool ended = false;
    std::size_t start = 0;
    for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
      const nlohmann::json j = nlohmann::json::parse(text.substr(start, nl - start), nullptr, false);
      if (j.is_discarded()) continue;
      if (j.contains("evaluation")) out[k].push_back(evaluation_from_json(j["evaluation"]));
      else if (j.contains("end")) ended = true;
      else failures.push_back(j);
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 130) interrupted = true;
    if (!ended && failures.empty() && !interrupted) {
      const std::string why = child_exit_reason(status);
      failures.push_back({{"died", "the evaluation at " + std::to_string(dps_pa[k]) + " Pa " +
                                       (why.empty() ? "ended without a result" : why)}});
    }
  }
  if (interrupted) throw Interrupted();
  if (!failures.empty()) {
    const nlohmann::json& f = failures.front();
    if (f.contains("numerical_error")) {
      const nlohmann::json& e = f["numerical_error"];
      throw NumericalError(e.at("guard"), e.at("step"), numerical_detail(e));
    }
    if (f.contains("input_error")) throw InputError(f["input_error"]);
    if (f.contains("error")) throw std::runtime_error(f["error"].get<std::string>());
    throw NumericalError("evaluation_process", 0, f.at("died").get<std::string>());
  }
  return out;
}

}  // namespace pcrit
