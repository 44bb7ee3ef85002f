from .serving.server import main

# Guarded: the worker processes (app.serving.workers) import the main module again under another name.
if __name__ == "__main__":
    main()
