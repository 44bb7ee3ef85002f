from .server import main

# Guarded: the worker processes (app.workers) import the main module again under another name.
if __name__ == "__main__":
    main()
