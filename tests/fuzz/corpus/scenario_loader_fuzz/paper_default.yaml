# The embedded default, written out: whrnn-src on a 40x40 hex grid.
algorithm: whrnn-src
grid: hex
width: 40
height: 40
subarea: 5x5
drones: 25
obstacles: 0.2
radius: 10
relay: true
alpha: 4
beta: 10
seed: 1
