package org.tafbm.morph;

/**
 * Bad input to a {@link MorphStrategy}: says what is wrong, and which geometry, with a machine-readable reason
 * code (for example {@code "empty-detailed"}, {@code "invalid-generalized"}, {@code "not-polygonal-detailed"},
 * {@code "multipart-generalized"}, {@code "non-finite-detailed"}, {@code "null-detailed"}).
 */
public class MorphInputException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;
    private final String reason;

    public MorphInputException(String reason, String message) {
        super(message);
        this.reason = reason;
    }

    /** The short lower-case reason code. */
    public String reason() {
        return reason;
    }
}
