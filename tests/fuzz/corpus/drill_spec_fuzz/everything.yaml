# Every fault the kernel can do, one after the other, on 6 agents.
name: everything
description: loss, bursty loss, partition into three, rate cap, domain cuts, kill -9 and restart
agents: 6
duration_s: 40
workload: probe
faults:
  - loss: {percent: 30}
    at_s: 2
    until_s: 6
  - bursty_loss: {good_percent: 0, bad_percent: 100, mean_good_s: 0.8, mean_bad_s: 0.2, hosts: [a0, a1]}
    at_s: 7
    until_s: 11
  - partition: {groups: [[a0, a1], [a2, a3], [a4, a5]]}
    at_s: 12
    until_s: 16
  - rate: {rate: 64kbit, hosts: [a3]}
    at_s: 17
    until_s: 21
  - cut_domain: {hosts: [a4], domains: [long_range]}
    at_s: 22
    until_s: 25
  - cut_domain: {hosts: [a5], domains: [short_range]}
    at_s: 26
    until_s: 29
  - kill: {hosts: [a2]}
    at_s: 30
    until_s: 32
