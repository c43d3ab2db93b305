"""What is made of episodes and results: the column vocabulary and tables, statistics, figures,
drawings, CO2 per vehicle.
"""
