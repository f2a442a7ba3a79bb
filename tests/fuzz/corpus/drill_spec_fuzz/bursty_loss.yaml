# Bursty loss, a two-state (Gilbert-Elliott) model: each affected host is
# "good" (good_percent loss) or "bad" (bad_percent loss); sojourn times are
# exponential with the given means, drawn by the runner (seeded) for each host
# independently, and each switch replaces that host's nftables rule.
# Long-run loss = (mean_good*good + mean_bad*bad) / (mean_good + mean_bad):
# here (1.0*2 + 0.3*90) / 1.3 ~ 22%, in bursts of ~0.3 s.
name: bursty_loss
description: Gilbert-Elliott bursty loss (good 2%, bad 90%, mean 1 s / 0.3 s) on every agent for 10 s
agents: 4
duration_s: 14
workload: probe
faults:
  - bursty_loss: {good_percent: 2, bad_percent: 90, mean_good_s: 1.0, mean_bad_s: 0.3}
    at_s: 2
    until_s: 12
