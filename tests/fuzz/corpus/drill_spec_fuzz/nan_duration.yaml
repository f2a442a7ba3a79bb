name: x
duration_s: .nan
