"""What a grade shows people: images and the text report."""
