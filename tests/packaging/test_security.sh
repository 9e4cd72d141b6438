#!/usr/bin/env bash
# What busboy's own code may not do, checked in its sources (the product, not the tests):
#  - run a shell or another program with its input: no system(), popen(), exec*(), QProcess;
#  - listen anywhere but where it is told: the only listening socket is robot_io/net/tcp.cpp's
#    TcpListener, which binds 127.0.0.1 unless given another address (busboy-ursim --bind), and
#    only the emulator makes listeners;
#  - discover a robot: no broadcast, multicast or name lookup; the robot's address is configured
#    (--robot HOST, a dotted IPv4 address);
#  - need root or set file modes: no chmod/umask/setuid; files are created with the user's umask.
#   test_security.sh SOURCE_DIR
set -euo pipefail
cd "$1"
product=(core twin robot_io runlog history report console widgets app)
fail=0
check() {  # check "what is forbidden" REGEX [allowed-file-regex]
  local what="$1" regex="$2" allowed="${3:-^$}"
  local hits
  hits="$(grep -rnE --include='*.cpp' --include='*.h' "$regex" "${product[@]}" | grep -vE "$allowed" || true)"
  if [ -n "$hits" ]; then
    echo "FAIL: $what:"
    echo "$hits"
    fail=1
  else
    echo "ok: $what"
  fi
}
check "a shell or another program run" '\b(system|popen|execv|execvp|execl|execlp|posix_spawn|fork)\s*\(|QProcess'
check "a listening socket outside robot_io/net/tcp.cpp" '\b(bind|listen)\s*\(::|::(bind|listen)\s*\(' '^robot_io/net/tcp\.cpp:'
check "a listener outside the emulator" 'TcpListener|ClientLoop' '^robot_io/(net|emulator)/'
check "broadcast, multicast or a name lookup" 'SO_BROADCAST|IP_ADD_MEMBERSHIP|multicast|getaddrinfo|gethostbyname|QHostInfo|QUdpSocket|QTcpServer'
check "file modes or privileges set" '\b(chmod|fchmod|umask|setuid|seteuid|setgid)\s*\(|setPermissions'
grep -q 'const std::string& address = "127.0.0.1"' robot_io/net/tcp.h || { echo "FAIL: TcpListener does not default to 127.0.0.1"; fail=1; }
exit "$fail"
