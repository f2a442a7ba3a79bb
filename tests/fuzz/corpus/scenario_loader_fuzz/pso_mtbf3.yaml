# The PSO baseline under the paper's communication failures (MTBF = 3 steps).
algorithm: pso
width: 40
height: 40
subarea: 5
drones: 50
mtbf: 3
mttr: 1
seed: 7
pso:
  inertia: 0.729
  cognitive: 1.49445
  social: 1.49445
