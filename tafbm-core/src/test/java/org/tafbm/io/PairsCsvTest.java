package org.tafbm.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.StringReader;
import java.util.List;
import org.junit.jupiter.api.Test;

class PairsCsvTest {
    private static List<PairsCsv.Row> read(String text) throws Exception {
        return PairsCsv.read(new StringReader(text), "in.csv");
    }

    @Test
    void quotedFieldsByteOrderMarkAndLineNumbers() throws Exception {
        List<PairsCsv.Row> rows = read("\uFEFFid,wkt_detailed,wkt_generalized,note\r\n"
                + "1,\"POLYGON ((0 0, 1 0, 1 1, 0 0))\",\"POLYGON ((0 0, 1 0, 1 1, 0 0))\",\"say \"\"hi\"\"\"\r\n"
                + "2,\"POLYGON ((0 0,\n 2 0, 2 2, 0 0))\",x,\"a, b\"\n");
        assertThat(rows).hasSize(2);
        assertThat(rows.get(0).id()).isEqualTo("1");
        assertThat(rows.get(0).columns()).containsKey("id").containsEntry("note", "say \"hi\"");
        assertThat(rows.get(1).wktDetailed()).isEqualTo("POLYGON ((0 0,\n 2 0, 2 2, 0 0))");
        assertThat(rows.get(1).line()).isEqualTo(3);
        assertThat(rows.get(1).columns()).containsEntry("note", "a, b");
    }

    @Test
    void aShortRowReadsItsMissingFieldsAsEmpty() throws Exception {
        List<PairsCsv.Row> rows = read("id,wkt_detailed,wkt_generalized\n7,POINT (1 1)\n");
        assertThat(rows.get(0).wktGeneralized()).isEmpty();
    }

    @Test
    void aFileThatIsNoPairsTableNamesFileAndLine() {
        assertThatThrownBy(() -> read("id,wkt_detailed\n1,x\n")).isInstanceOf(PairsCsv.PairsFormatException.class)
                .hasMessage("in.csv: line 1: no column 'wkt_generalized' in the header (need id, wkt_detailed,"
                        + " wkt_generalized)");
        assertThatThrownBy(() -> read("id,wkt_detailed,wkt_generalized\n1,\"open,x\n2,y,z\n"))
                .isInstanceOf(PairsCsv.PairsFormatException.class).hasMessage("in.csv: line 2: a quoted field is not closed");
        assertThatThrownBy(() -> read("")).isInstanceOf(PairsCsv.PairsFormatException.class)
                .hasMessageContaining("empty");
    }
}
