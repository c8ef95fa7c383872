# Sourced by scripts/test, scripts/sanitize and scripts/fuzz: `phase NAME COMMAND...` runs a
# command and records its wall time and CPU time (user + sys of every process it ran, from
# this shell's children times, so a shared machine's load does not blur it); `phase_report`
# prints the table. A failing command stops the script (set -e) after the report.
teamd_phases=()
teamd_ticks=$(getconf CLK_TCK)

teamd_children_cpu_ticks() {
  local -a stat
  read -r -a stat </proc/$$/stat  # fields 16 and 17: cutime, cstime of waited-for children
  echo $((stat[15] + stat[16]))
}

phase() {
  local name=$1
  shift
  local t0 c0 status=0
  t0=$(date +%s%N)
  c0=$(teamd_children_cpu_ticks)
  "$@" || status=$?
  local wall=$((($(date +%s%N) - t0) / 1000000))
  local cpu=$((($(teamd_children_cpu_ticks) - c0) * 1000 / teamd_ticks))
  teamd_phases+=("$(printf '%-26s %7d.%01d s wall %8d.%01d s CPU%s' "$name" $((wall / 1000)) $((wall % 1000 / 100)) \
    $((cpu / 1000)) $((cpu % 1000 / 100)) "$([ "$status" -eq 0 ] || echo "  FAILED (exit $status)")")")
  return "$status"
}

phase_report() {
  [ ${#teamd_phases[@]} -gt 0 ] || return 0
  echo "==== $1"
  printf '  %s\n' "${teamd_phases[@]}"
}
