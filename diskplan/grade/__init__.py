"""The grader: ``python -m diskplan.grade SUBMISSION...`` (:mod:`diskplan.grade.cli`).

Submissions run in child processes (:mod:`diskplan.grade.runner`, the child's script
:mod:`diskplan.grade.child`); each answer is judged against the world's known answer
(:mod:`diskplan.grade.judge`) with :func:`diskplan.check_path`; the outputs are the
summary table, JSON, Gradescope's results.json (:mod:`diskplan.grade.output`) and the
markdown report with pictures (:mod:`diskplan.grade.report`). The top of the import order:
nothing in the package imports it.
"""

from diskplan.grade.judge import RIGHT, STATUSES, WorldResult, judge
from diskplan.grade.runner import GradeOptions, SubmissionProcess, SubmissionResult, grade_submissions
from diskplan.grade.output import EXIT_BROKEN, EXIT_OK, EXIT_USAGE, EXIT_WRONG, exit_status, gradescope_json, results_json, summary_table
from diskplan.grade.report import draw_result, write_report
from diskplan.grade.cli import build_parser, load_worlds, main

__all__ = ["RIGHT", "STATUSES", "WorldResult", "judge", "GradeOptions", "SubmissionProcess", "SubmissionResult", "grade_submissions", "EXIT_BROKEN", "EXIT_OK", "EXIT_USAGE", "EXIT_WRONG", "exit_status", "gradescope_json", "results_json", "summary_table", "draw_result", "write_report", "build_parser", "load_worlds", "main"]
