/*
 * memory-sizes.c - one object per caller-owned structure of the core,
 * each as large as the structure, so that tools/memory-report.sh reads the
 * sizes of a build for any target with nm -S, without running anything.
 */
#include "nadir/nadir.h"

const char nadir_size_state[sizeof(nadir_state_t)] = {0};
const char nadir_size_orbit_work[sizeof(nadir_orbit_work_t)] = {0};
const char nadir_size_orbit_memory[sizeof(nadir_orbit_memory_t)] = {0};
const char nadir_size_gravity_work[sizeof(nadir_gravity_work_t)] = {0};
const char nadir_size_prop[sizeof(nadir_prop_t)] = {0};
const char nadir_size_prop_cfg[sizeof(nadir_prop_cfg_t)] = {0};
const char nadir_size_gravity_model[sizeof(nadir_gravity_model_t)] = {0};
const char nadir_size_sc[sizeof(nadir_sc_t)] = {0};
const char nadir_size_env[sizeof(nadir_env_t)] = {0};
const char nadir_size_cmd[sizeof(nadir_cmd_t)] = {0};
