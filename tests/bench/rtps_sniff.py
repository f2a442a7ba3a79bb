#!/usr/bin/env python3
"""Classifies the RTPS datagrams on the loopback interface for a few seconds:
data (user or discovery, with or without a piggybacked heartbeat),
ACKNACK-only, heartbeat-only. Root (AF_PACKET). Python cannot keep up with
tens of thousands of datagrams per second, so it samples: read the shares,
not the totals (count those with /proc/net/snmp).

usage: tests/bench/rtps_sniff.py [SECONDS]   (as root, while a launch runs)
"""
import collections
import socket
import struct
import sys
import time

ETH_P_IP = 0x0800
PACKET_HOST = 0  # on lo each datagram is seen once as received
NAMES = {0x06: "ACKNACK", 0x07: "HB", 0x15: "DATA", 0x16: "DATAFRAG",
         0x12: "NACKFRAG", 0x13: "HBFRAG"}
USER_WRITER_KINDS = (0x02, 0x03)  # entity kinds of user writers (keyed / no key)


def rtps_payload(frame):
    """The UDP payload of an Ethernet/IPv4 frame if it is RTPS, else None."""
    ip = frame[14:]
    if len(ip) < 20 or ip[9] != 17:  # not UDP
        return None
    payload = ip[(ip[0] & 0x0F) * 4 + 8:]
    return payload if payload[:4] == b"RTPS" else None


def classify(payload):
    """(kind of the datagram, the submessage names in it)."""
    i, names, user = 20, [], False  # 20: the RTPS header
    while i + 4 <= len(payload):
        sid, flags = payload[i], payload[i + 1]
        length = struct.unpack("<H" if flags & 1 else ">H", payload[i + 2:i + 4])[0]
        names.append(NAMES.get(sid, hex(sid)))
        if sid in (0x15, 0x16) and i + 16 <= len(payload):
            user = user or payload[i + 15] in USER_WRITER_KINDS  # writerId's kind
        if length == 0:
            break
        i += 4 + length
    kind = "+".join(sorted({n for n in names if n in NAMES.values()})) or "other"
    if "DATA" in kind:
        kind += " user" if user else " discovery"
    return kind, names


def main(argv):
    seconds = float(argv[1]) if len(argv) > 1 else 3.0
    sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.htons(ETH_P_IP))
    sock.bind(("lo", 0))
    sock.settimeout(0.5)
    kinds, submessages, total = collections.Counter(), collections.Counter(), 0
    end = time.time() + seconds
    while time.time() < end:
        try:
            frame, addr = sock.recvfrom(65535)
        except socket.timeout:
            continue
        payload = rtps_payload(frame) if addr[2] == PACKET_HOST else None
        if payload is None:
            continue
        kind, names = classify(payload)
        total += 1
        kinds[kind] += 1
        submessages.update(names)
    print(f"RTPS datagrams seen: {total} in {seconds:g} s (sampled)")
    for kind, n in kinds.most_common():
        print(f"  {kind:30s} {n:8d} {100.0 * n / max(1, total):5.1f}%")
    print("submessages:", dict(submessages.most_common()))


if __name__ == "__main__":
    main(sys.argv)
