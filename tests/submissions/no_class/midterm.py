"""Planted submission: a midterm.py without the class."""

ANSWER = 42


def plan(qI, qG):
    return None, []
