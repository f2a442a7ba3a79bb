# shellcheck shell=bash
# Generates the DDS configuration of each host from templates/ (sourced by
# hexswarm-hosts and ../podman/hexswarm-podman).
#
#   render_dds_configs DIR DISCOVERY HOST=ADDRESS...
# writes, for DISCOVERY = multicast | peers, a qos_profiles directory per host
# (what drone_agent/ground_world --qos-dir read): DIR/HOST/fastdds_profiles.xml
# (Fast DDS profile hexswarm_participant), DIR/HOST/cyclonedds.xml and a copy
# of the vendor-neutral QoS file (HEXSWARM_QOS_FILE, default
# qos_profiles/hexswarm_qos.yaml of this repository).

DDS_TEMPLATES="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/templates"
DDS_QOS_FILE="${HEXSWARM_QOS_FILE:-$DDS_TEMPLATES/../../../qos_profiles/hexswarm_qos.yaml}"
# Participants of one vendor per host and domain: one process per host (an
# agent or the world) has one participant per domain; 4 leaves room for a
# restarted process whose predecessor's participant has not yet expired.
DDS_PARTICIPANTS_PER_HOST=4

render_dds_template() {  # TEMPLATE OUT HOST ADDRESS FASTDDS_PEERS CYCLONE_PEERS
  local max_index=$((DDS_PARTICIPANTS_PER_HOST * 2 - 1))
  awk -v host="$3" -v address="$4" -v fpeers="$5" -v cpeers="$6" \
      -v pph="$DDS_PARTICIPANTS_PER_HOST" -v maxi="$max_index" '
    { gsub(/@HOST@/, host); gsub(/@ADDRESS@/, address);
      gsub(/@PARTICIPANTS_PER_HOST@/, pph); gsub(/@MAX_PARTICIPANT_INDEX@/, maxi);
      if ($0 ~ /@FASTDDS_PEERS@/) { print fpeers; next }
      if ($0 ~ /@CYCLONEDDS_PEERS@/) { print cpeers; next }
      print }' "$1" > "$2"
}

render_dds_configs() {
  local dir="$1" discovery="$2"; shift 2
  local fpeers="" cpeers="" pair
  for pair in "$@"; do
    fpeers+="            <locator><udpv4><address>${pair#*=}</address></udpv4></locator>"$'\n'
    cpeers+="        <Peer address=\"${pair#*=}\"/>"$'\n'
  done
  fpeers="${fpeers%$'\n'}"
  cpeers="${cpeers%$'\n'}"
  for pair in "$@"; do
    mkdir -p "$dir/${pair%%=*}"
    render_dds_template "$DDS_TEMPLATES/fastdds_${discovery}.xml.in" "$dir/${pair%%=*}/fastdds_profiles.xml" \
      "${pair%%=*}" "${pair#*=}" "$fpeers" "$cpeers"
    render_dds_template "$DDS_TEMPLATES/cyclonedds_${discovery}.xml.in" "$dir/${pair%%=*}/cyclonedds.xml" \
      "${pair%%=*}" "${pair#*=}" "$fpeers" "$cpeers"
    cp "$DDS_QOS_FILE" "$dir/${pair%%=*}/hexswarm_qos.yaml"
  done
}
