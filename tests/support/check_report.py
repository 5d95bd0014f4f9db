"""How the Python checks that ctest runs end: each problem on a line, then their count."""


def finish(problems, summary):
    """Prints every problem and "<count> <summary>"; returns the exit status (1 if any)."""
    for p in problems:
        print(p)
    print(f"{len(problems)} {summary}")
    return 1 if problems else 0
