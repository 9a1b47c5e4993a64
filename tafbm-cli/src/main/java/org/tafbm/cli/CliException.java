package org.tafbm.cli;

/**
 * A failure the user can act on: the message is one line that names the file (and line or feature) and what was
 * wrong; the command prints it without a stack trace and exits with {@link #exitCode()}.
 */
final class CliException extends RuntimeException {
    private static final long serialVersionUID = 1L;
    /** Input that cannot be read, output that cannot be written. */
    static final int INPUT = 1;

    private final int exitCode;

    CliException(String message) {
        this(message, INPUT);
    }

    CliException(String message, int exitCode) {
        super(message);
        this.exitCode = exitCode;
    }

    int exitCode() {
        return exitCode;
    }
}
