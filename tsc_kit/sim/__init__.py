"""The simulation layer: SUMO, the nets and their demand, the engine under both envs, the per-second
metrics.
"""
