mrknee_version: 0.1.0
name: seed-bench
mode: bench
