# shellcheck shell=bash
# Generates the DDS configuration of each host from qos_profiles/discovery/ (sourced by
# hexswarm-hosts and ../podman/hexswarm-podman).
#
#   render_dds_configs DIR DISCOVERY HOST=ADDRESS...
# writes, for DISCOVERY = multicast | peers, a qos_profiles directory per host
# (what drone_agent/ground_world --qos-dir read): each vendor's file, rendered
# from qos_profiles/discovery/<file>.<DISCOVERY>.in (fastdds_profiles.xml with the Fast DDS
# profile hexswarm_participant, cyclonedds.xml, ...: the file names the vendor
# registry gives), and a copy of the vendor-neutral QoS file
# (HEXSWARM_QOS_FILE, default qos_profiles/hexswarm_qos.yaml of this repository).

DDS_TEMPLATES="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../qos_profiles/discovery" && pwd)"
DDS_QOS_FILE="${HEXSWARM_QOS_FILE:-$DDS_TEMPLATES/../hexswarm_qos.yaml}"
# Participants of one vendor per host and domain: one process per host (an
# agent or the world) has one participant per domain; 4 leaves room for a
# restarted process whose predecessor's participant has not yet expired.
DDS_PARTICIPANTS_PER_HOST=4

render_dds_template() {  # TEMPLATE OUT HOST ADDRESS PEERS (space-separated addresses)
  local max_index=$((DDS_PARTICIPANTS_PER_HOST * 2 - 1))
  # A line with @PEER@ is written once per peer (a vendor's unicast peer list).
  awk -v host="$3" -v address="$4" -v peers="$5" \
      -v pph="$DDS_PARTICIPANTS_PER_HOST" -v maxi="$max_index" '
    BEGIN { n = split(peers, peer, " ") }
    { gsub(/@HOST@/, host); gsub(/@ADDRESS@/, address);
      gsub(/@PARTICIPANTS_PER_HOST@/, pph); gsub(/@MAX_PARTICIPANT_INDEX@/, maxi);
      if ($0 ~ /@PEER@/) {
        for (i = 1; i <= n; i++) { line = $0; gsub(/@PEER@/, peer[i], line); print line }
        next
      }
      print }' "$1" > "$2"
}

render_dds_configs() {
  local dir="$1" discovery="$2"; shift 2
  local peers="" pair template
  for pair in "$@"; do peers+="${pair#*=} "; done
  for pair in "$@"; do
    mkdir -p "$dir/${pair%%=*}"
    # Every vendor's file: qos_profiles/discovery/<file>.<discovery>.in renders <file>.
    for template in "$DDS_TEMPLATES"/*."${discovery}".in; do
      local file
      file="$(basename "$template" ".${discovery}.in")"
      render_dds_template "$template" "$dir/${pair%%=*}/$file" "${pair%%=*}" "${pair#*=}" "$peers"
    done
    cp "$DDS_QOS_FILE" "$dir/${pair%%=*}/hexswarm_qos.yaml"
  done
}
