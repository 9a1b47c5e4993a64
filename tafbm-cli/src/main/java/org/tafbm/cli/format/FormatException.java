package org.tafbm.cli.format;

/**
 * A file cannot be read or written as the format it claims to be. The message is one line that names the file
 * and, where it applies, the line, layer or feature and what was wrong.
 */
public final class FormatException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public FormatException(String message) {
        super(message);
    }

    public FormatException(String message, Throwable cause) {
        super(message, cause);
    }
}
