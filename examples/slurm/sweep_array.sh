#!/bin/bash
#SBATCH --array=0-9
#SBATCH --cpus-per-task=8
mrknee sweep sweep.yaml --out out/shard$SLURM_ARRAY_TASK_ID --jobs $SLURM_CPUS_PER_TASK --quiet
# then, once all tasks are done:  mrknee merge out/*
