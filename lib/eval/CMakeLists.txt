# lanegeo_eval (to be filled)
