import sys

if __name__ == "__main__" and sys.argv[1:2] == ["grade"]:
    # The workers' fork server imports the engine while the command line imports its own
    # modules below (grader.isolation.fork_server says why).
    from grader.isolation.fork_server import start_fork_server

    start_fork_server()

from grader.commands.cli import main

if __name__ == "__main__":
    sys.exit(main())
