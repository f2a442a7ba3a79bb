# shellcheck shell=bash
# leftovers RUN HOSTS: prints what of drill run RUN is still there (network
# namespaces, links, and for HOSTS=podman containers and networks); nothing
# when the run cleaned up. Sourced by the drill test scripts.
leftovers() {
  local run="$1" hosts="$2"
  ip netns list | grep "^${run}-" || true
  ip -o link show | grep -E ": ${run}(br|v[0-9]+)[@:]" || true
  if [ "$hosts" = podman ]; then
    CONTAINERS_CONF="$(dirname "${BASH_SOURCE[0]}")/../../deploy/podman/containers.conf" \
    CONTAINERS_STORAGE_CONF="${HEXSWARM_PODMAN_ROOT:-/var/tmp/hexswarm-podman}/storage.conf" \
      bash -c 'podman ps -a --format "{{.Names}}"; podman network ls --format "{{.Name}}"' |
      grep "^${run}-" || true
  fi
}
