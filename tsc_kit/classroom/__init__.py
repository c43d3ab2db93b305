"""What the lessons use in class: the widgets, the exercises' checks, the fast budgets, and the class
challenge (:mod:`tsc_kit.classroom.challenge`, also ``tsc_kit.challenge``; lesson 10).
"""
