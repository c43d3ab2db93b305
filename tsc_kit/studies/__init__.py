"""Studies declared on one engine: what a study is, the engine, a study's report, the paper's grid, the
network, regime and RESCO studies, the shipped results, the paper's claims.
"""
