# Paths, round sizes and input functions of the snow calibration stage (snow_calibration.smk).

from tiresnow.calibration.evaluate import calibration_rig_config, shares_bed
from tiresnow.calibration.search import round_sizes

CAL = config["calibration"]
CAL_DIR = f"{RDIR}/snow_calibration/{CAL['name']}"
CAL_LOGS = f"{LOGS}/snow_calibration/{CAL['name']}"
CAL_SIZES = round_sizes(CAL["search"]["evaluations"], CAL["search"]["batch"], CAL["search"]["polish"])
CAL_ROUNDS = len(CAL_SIZES)
CAL_PRESET = f"{CAL_DIR}/calibrated_{CAL['name']}.yaml"
CAL_RIG = calibration_rig_config(config)
CAL_SHARED_BED = shares_bed(config)


wildcard_constraints:
    cround="[0-9]+",
    ceval="[0-9]+",


def cal_round_size(r):
    return CAL_SIZES[int(r)]


def cal_search_params():
    """What the optimiser's proposals depend on (not the budget: a larger one reuses done rounds)."""
    return {k: CAL[k] for k in ("parameters",)} | {"search": {k: v for k, v in CAL["search"].items() if k != "evaluations"}}


def cal_previous_state(wildcards):
    r = int(wildcards.cround)
    return [f"{CAL_DIR}/round{r - 1}/state.json"] if r > 0 else []


def cal_round_evaluations(wildcards):
    return [f"{CAL_DIR}/round{wildcards.cround}/eval{j}.json" for j in range(cal_round_size(wildcards.cround))]
