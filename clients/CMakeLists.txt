# lanegeo CLI
