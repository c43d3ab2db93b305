"""What the lessons use in class: the widgets, the exercises' checks, the fast budgets.
"""
