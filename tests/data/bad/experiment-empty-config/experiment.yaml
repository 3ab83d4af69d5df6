# an experiment file with only a comment
