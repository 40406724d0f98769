#!/usr/bin/env bash
# A throw-away ssh server on 127.0.0.1 for tests, all of its state under one folder: its own host
# key, a user key, an sshd_config and a client ssh_config. Nothing outside DIR is read or written
# (no /etc/ssh, no ~/.ssh: the client runs with -F DIR/ssh_config and DIR/known_hosts).
#   sshd_local.sh start DIR   starts sshd on a free high port, waits until a login works, and
#                             writes DIR/sshlogin: `ssh -F DIR/ssh_config overtake-sshd`, an
#                             sshlogin for GNU parallel (--sshlogin) that logs in as this user
#   sshd_local.sh stop DIR    stops that sshd (by its pid file)
# Exit code 77 from `start`: sshd or ssh is not installed (Debian packages openssh-server,
# openssh-client) or cannot run here, with the reason on stderr; the caller skips its test.
#
# sshd running as root needs its privilege-separation folder /run/sshd, which the system's
# sshd service creates at boot. Where it is missing (sshd installed but never started as a
# service, e.g. in a container) this script does not create it: sshd runs in a mount namespace
# of its own (unshare -m) with a private tmpfs on /run that holds /run/sshd, so the system's
# /run is untouched. Its logins, and the jobs they run, see that empty /run.
set -uo pipefail

DAEMONS_NAME=sshd_local
# shellcheck source=local_daemons.sh
source "$(dirname "$0")/local_daemons.sh"

if [ "$action" = stop ]; then
  stop_daemons "$dir/sshd.pid"
  exit 0
fi
[ "$action" = start ] || fail "unknown action $action (start or stop)"

sshd=$(PATH=$PATH:/usr/sbin:/sbin command -v sshd) || skip "sshd not found: install openssh-server (scripts/install-deps.sh)"
for tool in ssh ssh-keygen; do
  command -v "$tool" >/dev/null 2>&1 || skip "$tool not found: install openssh-client"
done
# GNU parallel splits a list of sshlogins at commas and its ssh command line at spaces.
[[ "$dir" != *,* && "$dir" != *' '* ]] || fail "DIR must not hold a comma or a space: $dir"

rm -f "$dir"/host_key* "$dir"/user_key* "$dir/known_hosts"
ssh-keygen -q -t ed25519 -N '' -C overtake-sshd-host -f "$dir/host_key" || fail "ssh-keygen (host key) failed"
ssh-keygen -q -t ed25519 -N '' -C overtake-sshd-user -f "$dir/user_key" || fail "ssh-keygen (user key) failed"
cp "$dir/user_key.pub" "$dir/authorized_keys"
# The host key pinned under an alias: no first-use prompt, nothing learnt into any known_hosts.
echo "overtake-sshd $(cat "$dir/host_key.pub")" >"$dir/known_hosts"
user=$(id -un)

# Runs sshd (it forks into the background once it listens), in a mount namespace of its own
# when /run/sshd is needed and missing (see the header).
run_sshd() {
  if [ "$(id -u)" -ne 0 ] || [ -d /run/sshd ]; then
    "$sshd" "$@"
  else
    command -v unshare >/dev/null 2>&1 || skip "/run/sshd is missing and unshare (util-linux) is not installed"
    unshare -m sh -c 'mount -t tmpfs -o mode=755 overtake-sshd /run && mkdir -m 755 /run/sshd && exec "$0" "$@"' \
      "$sshd" "$@"
  fi
}

# A free port: the kernel picks one for a socket bound to port 0; another process may take it
# before sshd binds it, so a failed start is retried with a new port.
free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
started=0
for attempt in 1 2 3; do
  port=$(free_port) || fail "no free port"
  cat >"$dir/sshd_config" <<EOF
ListenAddress 127.0.0.1
Port $port
HostKey $dir/host_key
PidFile $dir/sshd.pid
AuthorizedKeysFile $dir/authorized_keys
AllowUsers $user
PermitRootLogin prohibit-password
PubkeyAuthentication yes
PasswordAuthentication no
KbdInteractiveAuthentication no
UsePAM no
# The keys live in a scratch folder under a world-writable /tmp, which strict modes refuse.
StrictModes no
PrintMotd no
LogLevel INFO
EOF
  cat >"$dir/ssh_config" <<EOF
Host overtake-sshd
  HostName 127.0.0.1
  Port $port
  User $user
  IdentityFile $dir/user_key
  IdentitiesOnly yes
  HostKeyAlias overtake-sshd
  UserKnownHostsFile $dir/known_hosts
  GlobalKnownHostsFile /dev/null
  StrictHostKeyChecking yes
  BatchMode yes
  LogLevel ERROR
EOF
  rm -f "$dir/sshd.pid"
  run_sshd -f "$dir/sshd_config" -E "$dir/sshd.log" 2>"$dir/sshd.err" || {
    grep -q "privilege separation\|unshare\|mount" "$dir/sshd.err" && skip "sshd cannot start here: $(cat "$dir/sshd.err")"
    continue
  }
  for _ in $(seq 50); do
    if ssh -F "$dir/ssh_config" overtake-sshd true 2>"$dir/ssh.err"; then
      started=1
      break 2
    fi
    sleep 0.1
  done
  bash "$0" stop "$dir"
done
[ "$started" = 1 ] || fail "no login to sshd on 127.0.0.1: $(cat "$dir/ssh.err" "$dir/sshd.err" "$dir/sshd.log" 2>/dev/null)"
echo "ssh -F $dir/ssh_config overtake-sshd" >"$dir/sshlogin"
echo "sshd_local: sshd (pid $(cat "$dir/sshd.pid")) on 127.0.0.1:$port, login: $(cat "$dir/sshlogin")"
