# The scaling experiment: every planner over fleet size x mission time x bases, on
# one map bundle per run of the experiment. Two maps, two runs:
#   deroa map build samples/synth-zhengzhou/region.yaml --out s.map             # 118 km x 121 km
#   deroa map synth --out big --width-km 400 --height-km 400 --cell-m 1000
#   deroa map build big/region.yaml --out big.map                               # 400 km x 400 km
#   deroa experiment scaling --map s.map   --config samples/synth-zhengzhou/scaling.yaml --out out/scaling-paper
#   deroa experiment scaling --map big.map --config samples/synth-zhengzhou/scaling.yaml --out out/scaling-400km
# On a cluster: tools/cluster/scaling.sbatch (Slurm array) or tools/cluster/scaling-parallel.sh
# (GNU parallel), one shard per task, then `deroa experiment merge`.
# bases: 1 = the mission's base (fleet.base_xy unset: the map centre); k > 1 = fleet.bases: k,
# the centres of k near-square parts of the map (4: the quadrants' centres), UAV i from base i mod k.
# Seeds: run r uses seed base_seed + r for every planner and cell (paired runs). Without a
# planners: key every planner of the registry runs, the search patterns (expanding-square,
# sector, creeping-line, rings) too; this file names the five its committed results were run
# with.
kind: scaling
mission: scaling-mission.yaml
base_seed: 7000
planners: [deroa, deroa-paper, pso, greedy, lawnmower]
scaling:
  fleet_sizes: [2, 10, 30, 100]
  times_min: [30, 150, 300]
  bases: [1, 4]
  runs: 10
