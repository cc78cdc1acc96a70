#pragma once
// Lines through a pipe between a forked child and its parent.
#include <string>

namespace pcrit {

// Writes text and a newline to fd, whole; a child whose parent is gone leaves with _exit(4), since
// nobody will read what it computed.
void write_line_or_exit(int fd, std::string text);
// Why a reaped child ended, from waitpid's status: "killed by signal …", "exited with status …", or ""
// after a normal end.
std::string child_exit_reason(int status);

}  // namespace pcrit
