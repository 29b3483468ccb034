<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:57:19.396610+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="/work/main/.venv/lib/python3.11/site-packages/sumo/tools/game/bs3d/bs.net.xml"/>
    </input>

    <output>
        <output-file value="networks/real_braunschweig/braunschweig.net.xml"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.rebuild value="true"/>
    </tls_building>

    <edge_removal>
        <keep-edges.explicit value="-121068757,-121068763,-121068764,-121068765,-122351619,-24396404,-25363135#0,-25363135#1,-25363135#2,-33070760#2,-33070760#3,-39085064,-47328513,-5724308#1,-5724308#2,-8034799#5,-8034799#6,121068757,121068763,121068764,121068765,122351619,166445405,166445406,166445407,166445412,23209601#3,24396404,25363135#0,25363135#1,25363135#2,29136063#0,29136063#1,29136063#2,29136063#3,30425847#0,30425847#1,33049438#0,33049438#1,33070760#2,33070760#3,39085064,4314834#3,47328513,5724308#1,5724308#2,61734682#3,7745711#0,7745711#1,7745711#2,7745716#0,7745716#1,8034799#5,8034799#6,9363503#0,9363503#1"/>
    </edge_removal>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="0"/>
        <junctions.limit-turn-speed value="-1.00"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604099.60,-5792153.74" convBoundary="421.04,338.15,834.57,703.98" origBoundary="10.525796,52.269679,10.549189,52.288860" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":1356130726_0" function="internal">
        <lane id=":1356130726_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="653.16,490.88 652.07,489.95 651.76,489.10 652.25,488.36 653.54,487.70"/>
    </edge>
    <edge id=":1356130728_0" function="internal">
        <lane id=":1356130728_0_0" index="0" allow="delivery" speed="9.72" length="5.07" shape="590.13,617.44 590.28,618.84 590.83,619.87 591.76,620.53 593.07,620.83"/>
    </edge>
    <edge id=":1356130728_1" function="internal">
        <lane id=":1356130728_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="590.13,617.44 589.30,618.62 588.49,619.00 587.70,618.58 586.93,617.36"/>
    </edge>
    <edge id=":1356130728_2" function="internal">
        <lane id=":1356130728_2_0" index="0" allow="delivery" speed="9.72" length="5.00" shape="583.76,620.39 585.12,620.23 586.10,619.67 586.70,618.71 586.93,617.36"/>
    </edge>
    <edge id=":1356130728_3" function="internal">
        <lane id=":1356130728_3_0" index="0" speed="13.89" length="9.25" shape="583.76,620.39 593.07,620.83"/>
        <lane id=":1356130728_3_1" index="1" speed="13.89" length="9.25" shape="583.68,623.59 592.84,624.02"/>
    </edge>
    <edge id=":1356130740_0" function="internal">
        <lane id=":1356130740_0_0" index="0" speed="8.33" length="9.42" shape="664.42,485.93 662.74,495.20"/>
    </edge>
    <edge id=":1356130740_1" function="internal">
        <lane id=":1356130740_1_0" index="0" allow="pedestrian" speed="8.33" length="7.88" shape="664.42,485.93 663.74,488.58 662.79,490.42 661.58,491.45 660.11,491.68"/>
    </edge>
    <edge id=":1356130740_2" function="internal">
        <lane id=":1356130740_2_0" index="0" allow="pedestrian" speed="8.33" length="7.96" shape="660.46,488.50 661.88,489.06 662.74,490.36 663.03,492.41 662.74,495.20"/>
    </edge>
    <edge id=":1356130740_3" function="internal">
        <lane id=":1356130740_3_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="660.46,488.50 661.56,489.43 661.88,490.26 661.39,491.02 660.11,491.68"/>
    </edge>
    <edge id=":1356130749_0" function="internal">
        <lane id=":1356130749_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="590.71,579.41 591.57,578.25 592.39,577.89 593.17,578.33 593.91,579.57"/>
    </edge>
    <edge id=":1356130757_0" function="internal">
        <lane id=":1356130757_0_0" index="0" allow="pedestrian" speed="8.33" length="5.03" shape="546.00,571.83 545.77,570.46 545.16,569.51 544.16,568.97 542.79,568.84"/>
    </edge>
    <edge id=":1356130757_1" function="internal">
        <lane id=":1356130757_1_0" index="0" speed="8.33" length="9.42" shape="546.00,571.83 545.72,562.41"/>
    </edge>
    <edge id=":1356130757_2" function="internal">
        <lane id=":1356130757_2_0" index="0" speed="8.33" length="1.44" shape="546.00,571.83 546.77,570.61"/>
    </edge>
    <edge id=":1356130757_9" function="internal">
        <lane id=":1356130757_9_0" index="0" speed="8.33" length="3.23" shape="546.77,570.61 547.56,570.19 548.37,570.57 549.19,571.75"/>
    </edge>
    <edge id=":1356130757_3" function="internal">
        <lane id=":1356130757_3_0" index="0" speed="8.33" length="9.45" shape="548.92,562.30 549.19,571.75"/>
    </edge>
    <edge id=":1356130757_4" function="internal">
        <lane id=":1356130757_4_0" index="0" allow="pedestrian" speed="8.33" length="3.27" shape="548.92,562.30 548.62,565.05 548.37,565.49"/>
    </edge>
    <edge id=":1356130757_5" function="internal">
        <lane id=":1356130757_5_0" index="0" speed="8.33" length="1.44" shape="548.92,562.30 548.16,563.53"/>
    </edge>
    <edge id=":1356130757_10" function="internal">
        <lane id=":1356130757_10_0" index="0" allow="pedestrian" speed="8.33" length="6.92" shape="548.37,565.49 547.49,567.06 545.55,568.32 542.79,568.84"/>
    </edge>
    <edge id=":1356130757_11" function="internal">
        <lane id=":1356130757_11_0" index="0" speed="8.33" length="3.23" shape="548.16,563.53 547.38,563.96 546.56,563.59 545.72,562.41"/>
    </edge>
    <edge id=":1356130757_6" function="internal">
        <lane id=":1356130757_6_0" index="0" allow="pedestrian" speed="8.33" length="5.07" shape="542.64,565.64 544.03,565.38 545.00,564.76 545.57,563.77 545.72,562.41"/>
    </edge>
    <edge id=":1356130757_7" function="internal">
        <lane id=":1356130757_7_0" index="0" allow="pedestrian" speed="8.33" length="10.27" shape="542.64,565.64 545.45,565.91 547.48,567.02 548.73,568.97 549.19,571.75"/>
    </edge>
    <edge id=":1356130757_8" function="internal">
        <lane id=":1356130757_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="542.64,565.64 543.88,566.38 544.31,567.16 543.95,567.98 542.79,568.84"/>
    </edge>
    <edge id=":1356130762_0" function="internal">
        <lane id=":1356130762_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="529.49,569.53 528.25,568.80 527.80,568.02 528.16,567.20 529.31,566.33"/>
    </edge>
    <edge id=":1356130767_0" function="internal">
        <lane id=":1356130767_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="650.75,563.76 649.85,562.63 649.70,561.75 650.32,561.11 651.71,560.70"/>
    </edge>
    <edge id=":1356130769_0" function="internal">
        <lane id=":1356130769_0_0" index="0" allow="delivery" speed="9.72" length="5.18" shape="684.31,570.91 685.76,571.17 686.94,570.94 687.85,570.23 688.49,569.03"/>
    </edge>
    <edge id=":1356130769_1" function="internal">
        <lane id=":1356130769_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="684.31,570.91 685.22,572.03 685.36,572.92 684.74,573.56 683.36,573.97"/>
    </edge>
    <edge id=":1356130769_2" function="internal">
        <lane id=":1356130769_2_0" index="0" allow="delivery" speed="9.72" length="5.06" shape="685.29,577.90 685.58,576.53 685.36,575.42 684.61,574.57 683.36,573.97"/>
    </edge>
    <edge id=":1356130769_3" function="internal">
        <lane id=":1356130769_3_0" index="0" speed="13.89" length="9.44" shape="685.29,577.90 688.49,569.03"/>
        <lane id=":1356130769_3_1" index="1" speed="13.89" length="9.44" shape="688.30,579.00 691.51,570.10"/>
    </edge>
    <edge id=":1367507446_0" function="internal">
        <lane id=":1367507446_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="588.24,674.17 589.47,674.92 589.90,675.71 589.53,676.52 588.36,677.37"/>
    </edge>
    <edge id=":1367507447_0" function="internal">
        <lane id=":1367507447_0_0" index="0" allow="delivery" speed="6.95" length="7.73" shape="553.94,678.68 551.84,678.46 550.30,677.62 549.35,676.15 548.97,674.07"/>
    </edge>
    <edge id=":1367507447_1" function="internal">
        <lane id=":1367507447_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="553.94,678.68 552.71,677.92 552.28,677.14 552.65,676.32 553.82,675.48"/>
    </edge>
    <edge id=":1367507447_2" function="internal">
        <lane id=":1367507447_2_0" index="0" allow="delivery" speed="6.95" length="2.58" shape="552.16,673.94 552.29,674.64 552.61,675.13 553.12,675.41 553.82,675.48"/>
    </edge>
    <edge id=":1367507447_3" function="internal">
        <lane id=":1367507447_3_0" index="0" speed="8.33" length="4.67" shape="552.16,673.94 551.41,675.17 550.63,675.61 549.81,675.24 548.97,674.07"/>
    </edge>
    <edge id=":1778997184_0" function="internal">
        <lane id=":1778997184_0_0" index="0" speed="13.89" length="0.29" shape="698.97,584.05 698.87,584.34"/>
        <lane id=":1778997184_0_1" index="1" speed="13.89" length="0.29" shape="695.92,583.06 695.84,583.31"/>
    </edge>
    <edge id=":1778997188_0" function="internal">
        <lane id=":1778997188_0_0" index="0" speed="13.89" length="0.27" shape="752.49,676.28 752.28,676.20"/>
        <lane id=":1778997188_0_1" index="1" speed="13.89" length="0.27" shape="753.60,673.28 753.31,673.17"/>
    </edge>
    <edge id=":26154200_0" function="internal">
        <lane id=":26154200_0_0" index="0" speed="11.11" length="9.04" shape="700.13,536.55 700.65,534.09 700.21,532.13 698.84,530.67 696.51,529.71"/>
    </edge>
    <edge id=":26154200_1" function="internal">
        <lane id=":26154200_1_0" index="0" speed="13.89" length="11.24" shape="700.13,536.55 703.93,525.99"/>
        <lane id=":26154200_1_1" index="1" speed="13.89" length="11.24" shape="703.14,537.64 706.94,527.06"/>
    </edge>
    <edge id=":264778809_0" function="internal">
        <lane id=":264778809_0_0" index="0" speed="8.33" length="9.43" shape="541.37,476.58 540.74,467.17"/>
    </edge>
    <edge id=":264778809_1" function="internal">
        <lane id=":264778809_1_0" index="0" allow="delivery" speed="6.95" length="3.36" shape="541.37,476.58 541.60,473.62 541.79,473.28"/>
    </edge>
    <edge id=":264778809_2" function="internal">
        <lane id=":264778809_2_0" index="0" speed="8.33" length="1.44" shape="541.37,476.58 542.09,475.33"/>
    </edge>
    <edge id=":264778809_9" function="internal">
        <lane id=":264778809_9_0" index="0" allow="delivery" speed="6.95" length="7.30" shape="541.79,473.28 542.73,471.54 544.76,470.34 547.71,470.00"/>
    </edge>
    <edge id=":264778809_10" function="internal">
        <lane id=":264778809_10_0" index="0" speed="8.33" length="3.23" shape="542.09,475.33 542.86,474.87 543.69,475.22 544.57,476.36"/>
    </edge>
    <edge id=":264778809_3" function="internal">
        <lane id=":264778809_3_0" index="0" allow="delivery" speed="6.95" length="5.12" shape="547.61,473.20 546.20,473.36 545.22,473.94 544.67,474.94 544.57,476.36"/>
    </edge>
    <edge id=":264778809_4" function="internal">
        <lane id=":264778809_4_0" index="0" allow="delivery" speed="6.95" length="10.21" shape="547.61,473.20 544.75,472.75 542.65,471.59 541.31,469.73 540.74,467.17"/>
    </edge>
    <edge id=":264778809_5" function="internal">
        <lane id=":264778809_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="547.61,473.20 546.43,472.37 546.06,471.55 546.48,470.77 547.71,470.00"/>
    </edge>
    <edge id=":264778809_6" function="internal">
        <lane id=":264778809_6_0" index="0" allow="delivery" speed="6.95" length="5.41" shape="543.93,466.95 544.24,468.25 544.97,469.19 546.13,469.77 547.71,470.00"/>
    </edge>
    <edge id=":264778809_7" function="internal">
        <lane id=":264778809_7_0" index="0" speed="8.33" length="9.43" shape="543.93,466.95 544.57,476.36"/>
    </edge>
    <edge id=":264778809_8" function="internal">
        <lane id=":264778809_8_0" index="0" speed="8.33" length="1.44" shape="543.93,466.95 543.21,468.20"/>
    </edge>
    <edge id=":264778809_11" function="internal">
        <lane id=":264778809_11_0" index="0" speed="8.33" length="3.23" shape="543.21,468.20 542.44,468.65 541.62,468.31 540.74,467.17"/>
    </edge>
    <edge id=":264778811_0" function="internal">
        <lane id=":264778811_0_0" index="0" speed="8.33" length="9.34" shape="590.48,520.14 581.15,519.76"/>
    </edge>
    <edge id=":264778811_1" function="internal">
        <lane id=":264778811_1_0" index="0" allow="delivery" speed="6.95" length="7.75" shape="590.48,520.14 587.74,519.78 585.81,519.09 584.69,518.05 584.38,516.67"/>
    </edge>
    <edge id=":264778811_2" function="internal">
        <lane id=":264778811_2_0" index="0" allow="delivery" speed="6.95" length="7.73" shape="587.57,516.86 587.10,518.18 585.88,519.10 583.89,519.63 581.15,519.76"/>
    </edge>
    <edge id=":264778811_3" function="internal">
        <lane id=":264778811_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="587.57,516.86 586.70,518.01 585.88,518.36 585.11,517.92 584.38,516.67"/>
    </edge>
    <edge id=":276419026_0" function="internal">
        <lane id=":276419026_0_0" index="0" speed="8.33" length="11.05" shape="544.44,524.85 543.89,513.81"/>
    </edge>
    <edge id=":276419026_1" function="internal">
        <lane id=":276419026_1_0" index="0" speed="8.33" length="4.67" shape="544.44,524.85 545.20,523.62 545.98,523.20 546.80,523.57 547.64,524.74"/>
    </edge>
    <edge id=":276419026_2" function="internal">
        <lane id=":276419026_2_0" index="0" speed="8.33" length="9.04" shape="553.13,519.17 550.65,519.48 548.91,520.51 547.91,522.26 547.64,524.74"/>
    </edge>
    <edge id=":276419026_3" function="internal">
        <lane id=":276419026_3_0" index="0" speed="8.33" length="11.77" shape="553.13,519.17 549.22,518.77 546.37,517.74 544.60,516.09 543.89,513.81"/>
    </edge>
    <edge id=":276419026_4" function="internal">
        <lane id=":276419026_4_0" index="0" speed="8.33" length="11.15" shape="547.08,513.60 547.64,524.74"/>
    </edge>
    <edge id=":276419026_5" function="internal">
        <lane id=":276419026_5_0" index="0" speed="8.33" length="4.67" shape="547.08,513.60 546.36,514.85 545.59,515.30 544.77,514.96 543.89,513.81"/>
    </edge>
    <edge id=":278878848_0" function="internal">
        <lane id=":278878848_0_0" index="0" speed="8.33" length="4.67" shape="620.65,425.39 619.77,424.24 619.64,423.36 620.28,422.73 621.67,422.35"/>
    </edge>
    <edge id=":28142772_0" function="internal">
        <lane id=":28142772_0_0" index="0" speed="13.89" length="0.29" shape="714.60,535.82 714.52,536.08"/>
        <lane id=":28142772_0_1" index="1" speed="13.89" length="0.29" shape="711.57,534.80 711.47,535.10"/>
    </edge>
    <edge id=":35651461_0" function="internal">
        <lane id=":35651461_0_0" index="0" speed="8.33" length="8.84" shape="543.54,508.61 543.04,506.29 541.91,504.65 540.12,503.68 537.70,503.39"/>
    </edge>
    <edge id=":35651461_1" function="internal">
        <lane id=":35651461_1_0" index="0" speed="8.33" length="10.80" shape="543.54,508.61 542.82,497.83"/>
    </edge>
    <edge id=":35651461_2" function="internal">
        <lane id=":35651461_2_0" index="0" speed="8.33" length="4.67" shape="543.54,508.61 544.26,507.36 545.03,506.91 545.86,507.25 546.73,508.40"/>
    </edge>
    <edge id=":35651461_3" function="internal">
        <lane id=":35651461_3_0" index="0" speed="8.33" length="10.81" shape="546.01,497.61 546.73,508.40"/>
    </edge>
    <edge id=":35651461_4" function="internal">
        <lane id=":35651461_4_0" index="0" speed="8.33" length="11.51" shape="546.01,497.61 545.63,500.09 544.12,501.88 541.48,502.98 537.70,503.39"/>
    </edge>
    <edge id=":35651461_5" function="internal">
        <lane id=":35651461_5_0" index="0" speed="8.33" length="4.67" shape="546.01,497.61 545.29,498.87 544.52,499.32 543.70,498.97 542.82,497.83"/>
    </edge>
    <edge id=":36854120_0" function="internal">
        <lane id=":36854120_0_0" index="0" allow="pedestrian" speed="2.78" length="4.67" shape="833.01,663.98 834.07,663.00 834.94,662.79 835.62,663.37 836.13,664.72"/>
    </edge>
    <edge id=":43242031_0" function="internal">
        <lane id=":43242031_0_0" index="0" speed="8.33" length="4.67" shape="535.92,395.79 536.64,394.54 537.41,394.08 538.24,394.43 539.12,395.57"/>
    </edge>
    <edge id=":43242035_0" function="internal">
        <lane id=":43242035_0_0" index="0" speed="11.11" length="9.03" shape="722.40,457.09 724.83,457.57 726.82,457.16 728.38,455.85 729.51,453.64"/>
    </edge>
    <edge id=":43242035_1" function="internal">
        <lane id=":43242035_1_0" index="0" speed="8.33" length="4.67" shape="722.40,457.09 723.26,458.24 723.38,459.13 722.73,459.75 721.34,460.11"/>
    </edge>
    <edge id=":43242035_2" function="internal">
        <lane id=":43242035_2_0" index="0" speed="11.11" length="9.04" shape="724.76,467.25 725.25,464.82 724.84,462.83 723.54,461.25 721.34,460.11"/>
    </edge>
    <edge id=":43242035_3" function="internal">
        <lane id=":43242035_3_0" index="0" speed="13.89" length="14.43" shape="724.76,467.25 729.51,453.64"/>
        <lane id=":43242035_3_1" index="1" speed="13.89" length="14.43" shape="727.78,468.32 732.54,454.68"/>
    </edge>
    <edge id=":43242043_0" function="internal">
        <lane id=":43242043_0_0" index="0" speed="13.89" length="0.23" shape="738.88,463.82 738.82,463.98"/>
        <lane id=":43242043_0_1" index="1" speed="13.89" length="0.23" shape="735.88,462.68 735.79,462.96"/>
    </edge>
    <edge id=":467011002_0" function="internal">
        <lane id=":467011002_0_0" index="0" speed="8.33" length="9.45" shape="548.67,666.54 548.32,657.10"/>
    </edge>
    <edge id=":467011002_1" function="internal">
        <lane id=":467011002_1_0" index="0" allow="pedestrian" speed="8.33" length="3.36" shape="548.67,666.54 548.97,663.62 549.18,663.26"/>
    </edge>
    <edge id=":467011002_2" function="internal">
        <lane id=":467011002_2_0" index="0" speed="8.33" length="1.44" shape="548.67,666.54 549.42,665.31"/>
    </edge>
    <edge id=":467011002_9" function="internal">
        <lane id=":467011002_9_0" index="0" allow="pedestrian" speed="8.33" length="7.23" shape="549.18,663.26 550.15,661.58 552.20,660.41 555.12,660.12"/>
    </edge>
    <edge id=":467011002_10" function="internal">
        <lane id=":467011002_10_0" index="0" speed="8.33" length="3.23" shape="549.42,665.31 550.20,664.88 551.02,665.25 551.87,666.41"/>
    </edge>
    <edge id=":467011002_3" function="internal">
        <lane id=":467011002_3_0" index="0" allow="pedestrian" speed="8.33" length="5.10" shape="554.97,663.32 553.57,663.46 552.58,664.02 552.01,665.01 551.87,666.41"/>
    </edge>
    <edge id=":467011002_4" function="internal">
        <lane id=":467011002_4_0" index="0" allow="pedestrian" speed="8.33" length="10.21" shape="554.97,663.32 552.14,662.82 550.08,661.62 548.81,659.71 548.32,657.10"/>
    </edge>
    <edge id=":467011002_5" function="internal">
        <lane id=":467011002_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="554.97,663.32 553.81,662.47 553.45,661.65 553.88,660.87 555.12,660.12"/>
    </edge>
    <edge id=":467011002_6" function="internal">
        <lane id=":467011002_6_0" index="0" allow="pedestrian" speed="8.33" length="5.34" shape="551.52,656.99 551.78,658.30 552.47,659.26 553.58,659.87 555.12,660.12"/>
    </edge>
    <edge id=":467011002_7" function="internal">
        <lane id=":467011002_7_0" index="0" speed="8.33" length="9.43" shape="551.52,656.99 551.87,666.41"/>
    </edge>
    <edge id=":467011002_8" function="internal">
        <lane id=":467011002_8_0" index="0" speed="8.33" length="1.44" shape="551.52,656.99 550.76,658.22"/>
    </edge>
    <edge id=":467011002_11" function="internal">
        <lane id=":467011002_11_0" index="0" speed="8.33" length="3.23" shape="550.76,658.22 549.97,658.64 549.16,658.27 548.32,657.10"/>
    </edge>
    <edge id=":467011004_0" function="internal">
        <lane id=":467011004_0_0" index="0" allow="pedestrian" speed="11.11" length="4.77" shape="648.96,668.31 650.23,668.31 651.28,667.94 652.09,667.18 652.67,666.05"/>
    </edge>
    <edge id=":467011004_1" function="internal">
        <lane id=":467011004_1_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="648.96,668.31 650.04,669.27 650.32,670.11 649.82,670.85 648.52,671.48"/>
    </edge>
    <edge id=":602783338_0" function="internal">
        <lane id=":602783338_0_0" index="0" allow="pedestrian" speed="2.78" length="4.67" shape="832.17,681.51 831.11,682.49 830.24,682.70 829.56,682.12 829.05,680.77"/>
    </edge>
    <edge id=":62004677_0" function="internal">
        <lane id=":62004677_0_0" index="0" speed="8.33" length="10.20" shape="662.68,524.88 652.53,523.90"/>
    </edge>
    <edge id=":62004677_1" function="internal">
        <lane id=":62004677_1_0" index="0" speed="8.33" length="8.49" shape="658.42,519.05 657.70,521.28 656.48,522.84 654.76,523.71 652.53,523.90"/>
    </edge>
    <edge id=":634580664_0" function="internal">
        <lane id=":634580664_0_0" index="0" speed="8.33" length="0.29" shape="520.18,503.65 519.88,503.65"/>
    </edge>
    <edge id=":70936994_0" function="internal">
        <lane id=":70936994_0_0" index="0" speed="8.33" length="9.05" shape="677.76,444.84 675.26,444.35 673.34,444.83 671.97,446.27 671.16,448.68"/>
    </edge>
    <edge id=":70936994_1" function="internal">
        <lane id=":70936994_1_0" index="0" speed="8.33" length="11.25" shape="677.76,444.84 667.12,441.16"/>
    </edge>
    <edge id=":70936994_2" function="internal">
        <lane id=":70936994_2_0" index="0" speed="8.33" length="4.67" shape="677.76,444.84 676.89,443.69 676.77,442.80 677.42,442.18 678.81,441.82"/>
    </edge>
    <edge id=":70936994_3" function="internal">
        <lane id=":70936994_3_0" index="0" speed="8.33" length="11.29" shape="668.15,438.13 678.81,441.82"/>
    </edge>
    <edge id=":70936994_4" function="internal">
        <lane id=":70936994_4_0" index="0" speed="8.33" length="11.92" shape="668.15,438.13 670.08,439.38 671.22,441.56 671.58,444.65 671.16,448.68"/>
    </edge>
    <edge id=":70936994_5" function="internal">
        <lane id=":70936994_5_0" index="0" speed="8.33" length="4.67" shape="668.15,438.13 669.03,439.28 669.15,440.16 668.51,440.79 667.12,441.16"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_0" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_0_0" index="0" speed="13.89" length="28.86" shape="681.70,651.85 674.78,649.59 668.02,647.72 661.18,646.15 654.02,644.80"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_0_1" index="1" speed="13.89" length="28.86" shape="682.76,648.83 675.75,646.55 668.81,644.63 661.80,643.01 654.56,641.65"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_2" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_2_0" index="0" speed="13.89" length="29.96" shape="682.76,648.83 675.36,645.03 670.99,639.84 669.64,633.26 671.31,625.29"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_3" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_3_0" index="0" speed="13.89" length="31.88" shape="680.37,628.62 676.65,635.61 671.11,640.11 663.74,642.12 654.56,641.65"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_4" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_4_0" index="0" speed="13.89" length="7.05" shape="680.37,628.62 676.86,631.19 674.18,631.49"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_10" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_10_0" index="0" speed="13.89" length="7.05" shape="674.18,631.49 672.33,629.52 671.31,625.29"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_5" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_5_0" index="0" speed="13.89" length="12.94" shape="656.88,628.02 661.20,628.20 664.54,627.62 666.91,626.28 668.30,624.19"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_6" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_6_0" index="0" speed="13.89" length="12.14" shape="656.34,631.18 659.82,634.47 660.68,637.31 658.93,639.70 657.63,640.28"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_11" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_11_0" index="0" speed="13.89" length="3.37" shape="657.63,640.28 654.56,641.65"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_7" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_7_0" index="0" speed="13.89" length="9.05" shape="657.87,651.35 658.37,648.86 657.89,646.93 656.44,645.58 654.02,644.80"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_8" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_8_0" index="0" speed="13.89" length="29.08" shape="657.87,651.35 668.30,624.19"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_8_1" index="1" speed="13.89" length="29.08" shape="660.89,652.42 671.31,625.29"/>
    </edge>
    <edge id=":cluster_26153656_34673725_0" function="internal">
        <lane id=":cluster_26153656_34673725_0_0" index="0" speed="11.11" length="9.40" shape="547.74,639.66 547.30,637.10 546.16,635.28 544.34,634.20 541.83,633.86"/>
    </edge>
    <edge id=":cluster_26153656_34673725_1" function="internal">
        <lane id=":cluster_26153656_34673725_1_0" index="0" speed="8.33" length="25.51" shape="547.74,639.66 547.02,614.16"/>
    </edge>
    <edge id=":cluster_26153656_34673725_2" function="internal">
        <lane id=":cluster_26153656_34673725_2_0" index="0" speed="11.11" length="20.13" shape="547.74,639.66 548.38,634.37 550.35,628.90 553.26,624.63 556.70,622.96"/>
    </edge>
    <edge id=":cluster_26153656_34673725_3" function="internal">
        <lane id=":cluster_26153656_34673725_3_0" index="0" speed="8.33" length="4.67" shape="547.74,639.66 548.50,638.43 549.28,638.01 550.10,638.38 550.94,639.55"/>
    </edge>
    <edge id=":cluster_26153656_34673725_4" function="internal">
        <lane id=":cluster_26153656_34673725_4_0" index="0" speed="11.11" length="9.02" shape="556.44,634.05 553.96,634.31 552.22,635.32 551.21,637.07 550.94,639.55"/>
    </edge>
    <edge id=":cluster_26153656_34673725_5" function="internal">
        <lane id=":cluster_26153656_34673725_5_0" index="0" speed="13.89" length="14.66" shape="556.44,634.05 541.83,633.86"/>
        <lane id=":cluster_26153656_34673725_5_1" index="1" speed="13.89" length="14.66" shape="556.51,630.85 541.80,630.66"/>
    </edge>
    <edge id=":cluster_26153656_34673725_7" function="internal">
        <lane id=":cluster_26153656_34673725_7_0" index="0" speed="11.11" length="21.18" shape="556.51,630.85 552.51,629.68 549.59,626.51 547.76,621.34 547.02,614.16"/>
    </edge>
    <edge id=":cluster_26153656_34673725_8" function="internal">
        <lane id=":cluster_26153656_34673725_8_0" index="0" speed="13.89" length="11.53" shape="556.51,630.85 553.60,628.80 552.66,626.81 553.69,624.86 556.70,622.96"/>
    </edge>
    <edge id=":cluster_26153656_34673725_9" function="internal">
        <lane id=":cluster_26153656_34673725_9_0" index="0" speed="11.11" length="9.77" shape="550.22,614.08 550.68,616.51 551.92,618.26 553.96,619.35 556.77,619.76"/>
    </edge>
    <edge id=":cluster_26153656_34673725_10" function="internal">
        <lane id=":cluster_26153656_34673725_10_0" index="0" speed="8.33" length="25.48" shape="550.22,614.08 550.94,639.55"/>
    </edge>
    <edge id=":cluster_26153656_34673725_11" function="internal">
        <lane id=":cluster_26153656_34673725_11_0" index="0" speed="11.11" length="19.63" shape="550.22,614.08 549.59,619.28 547.72,624.68 544.99,628.92 541.80,630.66"/>
    </edge>
    <edge id=":cluster_26153656_34673725_12" function="internal">
        <lane id=":cluster_26153656_34673725_12_0" index="0" speed="8.33" length="4.67" shape="550.22,614.08 549.45,615.30 548.66,615.72 547.85,615.34 547.02,614.16"/>
    </edge>

    <edge id="-121068757" from="1356130762" to="1356130757" priority="-1" type="highway.footway" shape="529.40,567.93 536.29,567.53 547.48,567.02">
        <lane id="-121068757_0" index="0" allow="pedestrian" speed="8.33" length="13.35" shape="529.31,566.33 536.21,565.93 542.64,565.64"/>
    </edge>
    <edge id="-121068763" from="1356130769" to="1356130767" priority="-1" type="highway.service">
        <lane id="-121068763_0" index="0" allow="delivery" speed="5.56" length="34.16" shape="683.36,573.97 650.75,563.76"/>
    </edge>
    <edge id="-121068764" from="1356130749" to="1356130728" priority="-1" type="highway.service" shape="592.31,579.49 592.00,585.50 589.16,590.01 588.42,622.10">
        <lane id="-121068764_0" index="0" allow="delivery" speed="5.56" length="38.70" shape="593.91,579.57 593.58,586.00 590.75,590.49 590.13,617.44"/>
    </edge>
    <edge id="-121068765" from="1356130726" to="1356130740" priority="-1" type="highway.footway" shape="653.35,489.29 659.51,490.01 663.60,490.45">
        <lane id="-121068765_0" index="0" allow="pedestrian" speed="8.33" length="6.97" shape="653.54,487.70 659.69,488.42 660.46,488.50"/>
    </edge>
    <edge id="-122351619" from="1367507446" to="1367507447" priority="-1" type="highway.service">
        <lane id="-122351619_0" index="0" allow="delivery" speed="5.56" length="34.44" shape="588.36,677.37 553.94,678.68"/>
    </edge>
    <edge id="-24396404" from="264778811" to="264778809" priority="-1" type="highway.service" shape="585.79,519.86 588.61,472.85 542.63,471.45">
        <lane id="-24396404_0" index="0" allow="delivery" speed="5.56" length="81.67" shape="584.38,516.67 586.91,474.40 547.61,473.20"/>
    </edge>
    <edge id="-25363135#0" from="276419026" to="35651461" priority="-1" type="highway.residential">
        <lane id="-25363135#0_0" index="0" speed="8.33" length="5.21" shape="543.89,513.81 543.54,508.61"/>
    </edge>
    <edge id="-25363135#1" from="1356130757" to="276419026" priority="-1" type="highway.residential">
        <lane id="-25363135#1_0" index="0" speed="8.33" length="37.59" shape="545.72,562.41 544.44,524.85"/>
    </edge>
    <edge id="-25363135#2" from="cluster_26153656_34673725" to="1356130757" priority="-1" type="highway.residential" shape="548.79,621.17 547.48,567.02">
        <lane id="-25363135#2_0" index="0" speed="8.33" length="42.35" shape="547.02,614.16 546.00,571.83"/>
    </edge>
    <edge id="-33070760#2" from="264778809" to="43242031" priority="-1" type="highway.residential">
        <lane id="-33070760#2_0" index="0" speed="8.33" length="71.54" shape="540.74,467.17 535.92,395.79"/>
    </edge>
    <edge id="-33070760#3" from="35651461" to="264778809" priority="-1" type="highway.residential">
        <lane id="-33070760#3_0" index="0" speed="8.33" length="21.30" shape="542.82,497.83 541.37,476.58"/>
    </edge>
    <edge id="-39085064" from="467011004" to="467011002" priority="-1" type="highway.footway" shape="652.81,670.46 606.60,664.03 550.07,661.50">
        <lane id="-39085064_0" index="0" allow="pedestrian" speed="8.33" length="94.00" shape="648.52,671.48 606.45,665.63 554.97,663.32"/>
    </edge>
    <edge id="-47328513" from="602783338" to="36854120" priority="-1" type="highway.path">
        <lane id="-47328513_0" index="0" allow="pedestrian" speed="2.78" length="17.25" shape="829.05,680.77 833.01,663.98"/>
    </edge>
    <edge id="-5724308#1" from="70936994" to="278878848" priority="-1" type="highway.residential">
        <lane id="-5724308#1_0" index="0" speed="8.33" length="49.08" shape="667.12,441.16 620.65,425.39"/>
    </edge>
    <edge id="-5724308#2" from="43242035" to="70936994" priority="-1" type="highway.residential">
        <lane id="-5724308#2_0" index="0" speed="8.33" length="46.18" shape="721.34,460.11 677.76,444.84"/>
    </edge>
    <edge id="-8034799#5" from="467011002" to="1367507447" priority="-1" type="highway.residential">
        <lane id="-8034799#5_0" index="0" speed="8.33" length="7.54" shape="551.87,666.41 552.16,673.94"/>
    </edge>
    <edge id="-8034799#6" from="cluster_26153656_34673725" to="467011002" priority="-1" type="highway.residential" shape="549.09,632.18 550.07,661.50">
        <lane id="-8034799#6_0" index="0" speed="8.33" length="17.45" shape="550.94,639.55 551.52,656.99"/>
    </edge>
    <edge id="121068757" from="1356130757" to="1356130762" priority="-1" type="highway.footway" shape="547.48,567.02 536.29,567.53 529.40,567.93">
        <lane id="121068757_0" index="0" allow="pedestrian" speed="8.33" length="13.31" shape="542.79,568.84 536.37,569.13 529.49,569.53"/>
    </edge>
    <edge id="121068763" from="1356130767" to="1356130769" priority="-1" type="highway.service">
        <lane id="121068763_0" index="0" allow="delivery" speed="5.56" length="34.16" shape="651.71,560.70 684.31,570.91"/>
    </edge>
    <edge id="121068764" from="1356130728" to="1356130749" priority="-1" type="highway.service" shape="588.42,622.10 589.16,590.01 592.00,585.50 592.31,579.49">
        <lane id="121068764_0" index="0" allow="delivery" speed="5.56" length="38.79" shape="586.93,617.36 587.57,589.53 590.42,585.00 590.71,579.41"/>
    </edge>
    <edge id="121068765" from="1356130740" to="1356130726" priority="-1" type="highway.footway" shape="663.60,490.45 659.51,490.01 653.35,489.29">
        <lane id="121068765_0" index="0" allow="pedestrian" speed="8.33" length="7.00" shape="660.11,491.68 659.33,491.60 653.16,490.88"/>
    </edge>
    <edge id="122351619" from="1367507447" to="1367507446" priority="-1" type="highway.service">
        <lane id="122351619_0" index="0" allow="delivery" speed="5.56" length="34.44" shape="553.82,675.48 588.24,674.17"/>
    </edge>
    <edge id="166445405" from="1778997184" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.primary" spreadType="center" shape="697.40,583.69 680.27,633.86">
        <lane id="166445405_0" index="0" speed="13.89" length="47.91" shape="698.87,584.34 683.37,629.72"/>
        <lane id="166445405_1" index="1" speed="13.89" length="47.91" shape="695.84,583.31 680.37,628.62"/>
    </edge>
    <edge id="166445406" from="28142772" to="1778997184" priority="-1" type="highway.primary" spreadType="center">
        <lane id="166445406_0" index="0" speed="13.89" length="50.42" shape="714.52,536.08 698.97,584.05"/>
        <lane id="166445406_1" index="1" speed="13.89" length="50.42" shape="711.47,535.10 695.92,583.06"/>
    </edge>
    <edge id="166445407" from="1778997188" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.secondary" spreadType="center" shape="752.92,674.73 713.92,661.39 674.26,647.56">
        <lane id="166445407_0" index="0" speed="13.89" length="74.65" shape="752.28,676.20 713.40,662.90 681.70,651.85"/>
        <lane id="166445407_1" index="1" speed="13.89" length="74.65" shape="753.31,673.17 714.44,659.88 682.76,648.83"/>
    </edge>
    <edge id="166445412" from="1356130728" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.primary" spreadType="center" shape="588.42,622.10 609.49,623.60 628.17,626.33 667.56,630.86">
        <lane id="166445412_0" index="0" speed="13.89" length="64.08" shape="593.07,620.83 609.66,622.01 628.38,624.74 656.88,628.02"/>
        <lane id="166445412_1" index="1" speed="13.89" length="64.08" shape="592.84,624.02 609.32,625.19 627.96,627.92 656.34,631.18"/>
    </edge>
    <edge id="23209601#3" from="cluster_26153656_34673725" to="1356130728" priority="-1" type="highway.primary" spreadType="center" shape="548.79,621.17 588.42,622.10">
        <lane id="23209601#3_0" index="0" speed="13.89" length="26.99" shape="556.77,619.76 583.76,620.39"/>
        <lane id="23209601#3_1" index="1" speed="13.89" length="26.99" shape="556.70,622.96 583.68,623.59"/>
    </edge>
    <edge id="24396404" from="264778809" to="264778811" priority="-1" type="highway.service" shape="542.63,471.45 588.61,472.85 585.79,519.86">
        <lane id="24396404_0" index="0" allow="delivery" speed="5.56" length="88.26" shape="547.71,470.00 590.31,471.30 587.57,516.86"/>
    </edge>
    <edge id="25363135#0" from="35651461" to="276419026" priority="-1" type="highway.residential">
        <lane id="25363135#0_0" index="0" speed="8.33" length="5.21" shape="546.73,508.40 547.08,513.60"/>
    </edge>
    <edge id="25363135#1" from="276419026" to="1356130757" priority="-1" type="highway.residential">
        <lane id="25363135#1_0" index="0" speed="8.33" length="37.59" shape="547.64,524.74 548.92,562.30"/>
    </edge>
    <edge id="25363135#2" from="1356130757" to="cluster_26153656_34673725" priority="-1" type="highway.residential" shape="547.48,567.02 548.79,621.17">
        <lane id="25363135#2_0" index="0" speed="8.33" length="42.35" shape="549.19,571.75 550.22,614.08"/>
    </edge>
    <edge id="29136063#0" from="cluster_104171179_28142770_28298581_28298587" to="1356130769" priority="-1" type="highway.primary" spreadType="center" shape="667.56,630.86 688.47,573.89">
        <lane id="29136063#0_0" index="0" speed="13.89" length="49.31" shape="668.30,624.19 685.29,577.90"/>
        <lane id="29136063#0_1" index="1" speed="13.89" length="49.31" shape="671.31,625.29 688.30,579.00"/>
    </edge>
    <edge id="29136063#1" from="1356130769" to="26154200" priority="-1" type="highway.primary" spreadType="center" shape="688.47,573.89 695.78,553.24 703.66,531.53">
        <lane id="29136063#1_0" index="0" speed="13.89" length="34.49" shape="688.49,569.03 694.27,552.70 700.13,536.55"/>
        <lane id="29136063#1_1" index="1" speed="13.89" length="34.49" shape="691.51,570.10 697.29,553.78 703.14,537.64"/>
    </edge>
    <edge id="29136063#2" from="26154200" to="43242035" priority="-1" type="highway.primary" spreadType="center">
        <lane id="29136063#2_0" index="0" speed="13.89" length="62.32" shape="703.93,525.99 724.76,467.25"/>
        <lane id="29136063#2_1" index="1" speed="13.89" length="62.32" shape="706.94,527.06 727.78,468.32"/>
    </edge>
    <edge id="29136063#3" from="43242035" to="26193288" priority="-1" type="highway.primary" spreadType="center" shape="728.68,460.99 769.62,341.84 770.90,338.15">
        <lane id="29136063#3_0" index="0" speed="13.89" length="122.67" shape="729.51,453.64 768.11,341.32 769.39,337.63"/>
        <lane id="29136063#3_1" index="1" speed="13.89" length="122.67" shape="732.54,454.68 771.13,342.36 772.41,338.67"/>
    </edge>
    <edge id="30425847#0" from="cluster_104171179_28142770_28298581_28298587" to="cluster_26153656_34673725" priority="-1" type="highway.primary" spreadType="center" shape="661.98,644.53 632.34,639.49 603.95,635.34 576.06,633.15 549.09,632.18">
        <lane id="30425847#0_0" index="0" speed="13.89" length="98.53" shape="654.02,644.80 632.09,641.07 603.77,636.93 575.97,634.75 556.44,634.05"/>
        <lane id="30425847#0_1" index="1" speed="13.89" length="98.53" shape="654.56,641.65 632.59,637.91 604.13,633.75 576.15,631.55 556.51,630.85"/>
    </edge>
    <edge id="30425847#1" from="cluster_26153656_34673725" to="271359580" priority="-1" type="highway.primary" spreadType="center" shape="549.09,632.18 525.25,632.43 421.04,634.48">
        <lane id="30425847#1_0" index="0" speed="13.89" length="120.79" shape="541.83,633.86 525.27,634.03 421.07,636.08"/>
        <lane id="30425847#1_1" index="1" speed="13.89" length="120.79" shape="541.80,630.66 525.23,630.83 421.01,632.88"/>
    </edge>
    <edge id="33049438#0" from="27557127" to="43242043" priority="-1" type="highway.primary" spreadType="center" shape="781.80,345.91 780.62,348.97 768.28,381.51 737.34,463.36">
        <lane id="33049438#0_0" index="0" speed="13.89" length="125.47" shape="783.29,346.49 782.11,349.54 769.78,382.08 738.88,463.82"/>
        <lane id="33049438#0_1" index="1" speed="13.89" length="125.47" shape="780.31,345.33 779.13,348.40 766.78,380.94 735.88,462.68"/>
    </edge>
    <edge id="33049438#1" from="43242043" to="28142772" priority="-1" type="highway.primary" spreadType="center">
        <lane id="33049438#1_0" index="0" speed="13.89" length="75.81" shape="738.82,463.98 714.60,535.82"/>
        <lane id="33049438#1_1" index="1" speed="13.89" length="75.81" shape="735.79,462.96 711.57,534.80"/>
    </edge>
    <edge id="33070760#2" from="43242031" to="264778809" priority="-1" type="highway.residential">
        <lane id="33070760#2_0" index="0" speed="8.33" length="71.54" shape="539.12,395.57 543.93,466.95"/>
    </edge>
    <edge id="33070760#3" from="264778809" to="35651461" priority="-1" type="highway.residential">
        <lane id="33070760#3_0" index="0" speed="8.33" length="21.30" shape="544.57,476.36 546.01,497.61"/>
    </edge>
    <edge id="39085064" from="467011002" to="467011004" priority="-1" type="highway.footway" shape="550.07,661.50 606.60,664.03 652.81,670.46">
        <lane id="39085064_0" index="0" allow="pedestrian" speed="8.33" length="94.30" shape="555.12,660.12 606.75,662.43 648.96,668.31"/>
    </edge>
    <edge id="4314834#3" from="467011004" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.tertiary" spreadType="center" shape="652.81,670.46 661.98,644.53">
        <lane id="4314834#3_0" index="0" speed="13.89" length="15.59" shape="652.67,666.05 657.87,651.35"/>
        <lane id="4314834#3_1" index="1" speed="13.89" length="15.59" shape="655.69,667.12 660.89,652.42"/>
    </edge>
    <edge id="47328513" from="36854120" to="602783338" priority="-1" type="highway.path">
        <lane id="47328513_0" index="0" allow="pedestrian" speed="2.78" length="17.25" shape="836.13,664.72 832.17,681.51"/>
    </edge>
    <edge id="5724308#1" from="278878848" to="70936994" priority="-1" type="highway.residential">
        <lane id="5724308#1_0" index="0" speed="8.33" length="49.08" shape="621.67,422.35 668.15,438.13"/>
    </edge>
    <edge id="5724308#2" from="70936994" to="43242035" priority="-1" type="highway.residential">
        <lane id="5724308#2_0" index="0" speed="8.33" length="46.18" shape="678.81,441.82 722.40,457.09"/>
    </edge>
    <edge id="61734682#3" from="440696683" to="1778997188" priority="-1" type="highway.secondary" spreadType="center" shape="829.97,703.98 792.62,689.48 752.92,674.73">
        <lane id="61734682#3_0" index="0" speed="13.89" length="82.28" shape="829.39,705.47 792.05,690.98 752.49,676.28"/>
        <lane id="61734682#3_1" index="1" speed="13.89" length="82.28" shape="830.55,702.49 793.19,687.98 753.60,673.28"/>
    </edge>
    <edge id="7745711#0" from="26154200" to="62004677" priority="-1" type="highway.residential" spreadType="center" shape="703.66,531.53 693.11,528.84 657.49,524.20">
        <lane id="7745711#0_0" index="0" speed="8.33" length="34.20" shape="696.51,529.71 693.11,528.84 662.68,524.88"/>
    </edge>
    <edge id="7745711#1" from="62004677" to="264778811" priority="-1" type="highway.residential" spreadType="center">
        <lane id="7745711#1_0" index="0" speed="8.33" length="62.16" shape="652.53,523.90 590.48,520.14"/>
    </edge>
    <edge id="7745711#2" from="264778811" to="276419026" priority="-1" type="highway.residential" spreadType="center">
        <lane id="7745711#2_0" index="0" speed="8.33" length="28.03" shape="581.15,519.76 553.13,519.17"/>
    </edge>
    <edge id="7745716#0" from="35651461" to="634580664" priority="-1" type="highway.residential" spreadType="center">
        <lane id="7745716#0_0" index="0" speed="8.33" length="17.53" shape="537.70,503.39 520.18,503.65"/>
    </edge>
    <edge id="7745716#1" from="634580664" to="270703437" priority="-1" type="highway.residential" spreadType="center" shape="520.03,503.65 486.85,504.59 445.91,505.75">
        <lane id="7745716#1_0" index="0" speed="8.33" length="74.00" shape="519.88,503.65 486.85,504.59 445.91,505.75"/>
    </edge>
    <edge id="8034799#5" from="1367507447" to="467011002" priority="-1" type="highway.residential">
        <lane id="8034799#5_0" index="0" speed="8.33" length="7.54" shape="548.97,674.07 548.67,666.54"/>
    </edge>
    <edge id="8034799#6" from="467011002" to="cluster_26153656_34673725" priority="-1" type="highway.residential" shape="550.07,661.50 549.09,632.18">
        <lane id="8034799#6_0" index="0" speed="8.33" length="17.45" shape="548.32,657.10 547.74,639.66"/>
    </edge>
    <edge id="9363503#0" from="70936994" to="1356130740" priority="-1" type="highway.residential" spreadType="center">
        <lane id="9363503#0_0" index="0" speed="8.33" length="37.86" shape="671.16,448.68 664.42,485.93"/>
    </edge>
    <edge id="9363503#1" from="1356130740" to="62004677" priority="-1" type="highway.residential" spreadType="center">
        <lane id="9363503#1_0" index="0" speed="8.33" length="24.24" shape="662.74,495.20 658.42,519.05"/>
    </edge>

    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="0" offset="0">
        <phase duration="27" state="rrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrryyy"/>
        <phase duration="27" state="GGgrrGgrrr"/>
        <phase duration="3"  state="yyyrrGyrrr"/>
        <phase duration="27" state="rrrGgGrrrr"/>
        <phase duration="3"  state="rrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="1" offset="0">
        <phase duration="27" state="rrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrryyy"/>
        <phase duration="27" state="GGgrrGgrrr"/>
        <phase duration="3"  state="yyyrrGyrrr"/>
        <phase duration="27" state="rrrGgGrrrr"/>
        <phase duration="3"  state="rrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="2" offset="0">
        <phase duration="27" state="rrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrryyy"/>
        <phase duration="27" state="GGgrrGgrrr"/>
        <phase duration="3"  state="yyyrrGyrrr"/>
        <phase duration="27" state="rrrGgGrrrr"/>
        <phase duration="3"  state="rrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="3" offset="0">
        <phase duration="27" state="rrrrrrrGGG"/>
        <phase duration="3"  state="rrrrrrryyy"/>
        <phase duration="27" state="GGgrrGgrrr"/>
        <phase duration="3"  state="yyyrrGyrrr"/>
        <phase duration="27" state="rrrGgGrrrr"/>
        <phase duration="3"  state="rrryyyrrrr"/>
    </tlLogic>

    <junction id="1356130726" type="priority" x="653.35" y="489.29" incLanes="121068765_0" intLanes=":1356130726_0_0" shape="653.35,489.29 652.98,492.47 653.35,489.29">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130728" type="priority" x="588.42" y="622.10" incLanes="-121068764_0 23209601#3_0 23209601#3_1" intLanes=":1356130728_0_0 :1356130728_1_0 :1356130728_2_0 :1356130728_3_0 :1356130728_3_1" shape="592.73,625.62 593.19,619.23 591.73,617.47 585.33,617.33 583.80,618.79 583.64,625.19">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="1356130740" type="priority" x="663.60" y="490.45" incLanes="9363503#0_0 -121068765_0" intLanes=":1356130740_0_0 :1356130740_1_0 :1356130740_2_0 :1356130740_3_0" shape="665.99,486.22 662.84,485.65 660.63,486.91 659.94,493.27 661.17,494.91 664.32,495.48">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="1356130749" type="priority" x="592.31" y="579.49" incLanes="121068764_0" intLanes=":1356130749_0_0" shape="592.31,579.49 589.11,579.33 592.31,579.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130757" type="priority" x="547.48" y="567.02" incLanes="-25363135#2_0 25363135#1_0 -121068757_0" intLanes=":1356130757_0_0 :1356130757_1_0 :1356130757_9_0 :1356130757_3_0 :1356130757_10_0 :1356130757_11_0 :1356130757_6_0 :1356130757_7_0 :1356130757_8_0" shape="544.40,571.87 550.79,571.71 550.52,562.25 544.12,562.47 542.57,564.04 542.86,570.43">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="1356130762" type="priority" x="529.40" y="567.93" incLanes="121068757_0" intLanes=":1356130762_0_0" shape="529.40,567.93 529.59,571.12 529.40,567.93">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130767" type="priority" x="651.23" y="562.23" incLanes="-121068763_0" intLanes=":1356130767_0_0" shape="651.23,562.23 650.27,565.28 651.23,562.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130769" type="priority" x="688.47" y="573.89" incLanes="121068763_0 29136063#0_0 29136063#0_1" intLanes=":1356130769_0_0 :1356130769_1_0 :1356130769_2_0 :1356130769_3_0 :1356130769_3_1" shape="693.02,570.64 686.98,568.50 684.79,569.38 682.88,575.49 683.79,577.35 689.80,579.55">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="1367507446" type="priority" x="588.30" y="675.77" incLanes="122351619_0" intLanes=":1367507446_0_0" shape="588.30,675.77 588.18,672.57 588.30,675.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1367507447" type="priority" x="550.69" y="677.20" incLanes="-122351619_0 -8034799#5_0" intLanes=":1367507447_0_0 :1367507447_1_0 :1367507447_2_0 :1367507447_3_0" shape="554.00,680.28 553.76,673.88 547.37,674.13">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="1778997184" type="priority" x="697.40" y="583.69" incLanes="166445406_0 166445406_1" intLanes=":1778997184_0_0 :1778997184_0_1" shape="700.49,584.54 694.40,582.57 694.33,582.79 700.38,584.86">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1778997188" type="priority" x="752.92" y="674.73" incLanes="61734682#3_0 61734682#3_1" intLanes=":1778997188_0_0 :1778997188_0_1" shape="751.93,677.78 754.16,671.78 753.83,671.66 751.76,677.71">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="26154200" type="priority" x="703.66" y="531.53" incLanes="29136063#1_0 29136063#1_1" intLanes=":26154200_0_0 :26154200_1_0 :26154200_1_1" shape="708.45,527.59 702.42,525.45 696.91,528.16 696.12,531.26 698.63,536.01 704.65,538.19">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="26193288" type="dead_end" x="770.90" y="338.15" incLanes="29136063#3_0 29136063#3_1" intLanes="" shape="767.88,337.10 773.92,339.20"/>
    <junction id="264778809" type="priority" x="542.63" y="471.45" incLanes="-33070760#3_0 -24396404_0 33070760#2_0" intLanes=":264778809_0_0 :264778809_9_0 :264778809_10_0 :264778809_3_0 :264778809_4_0 :264778809_5_0 :264778809_6_0 :264778809_7_0 :264778809_11_0" shape="539.78,476.69 546.16,476.25 547.56,474.80 547.76,468.40 545.53,466.84 539.14,467.27">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="264778811" type="priority" x="585.79" y="519.86" incLanes="7745711#1_0 24396404_0" intLanes=":264778811_0_0 :264778811_1_0 :264778811_2_0 :264778811_3_0" shape="590.38,521.74 590.58,518.55 589.17,516.96 582.78,516.58 581.18,518.16 581.12,521.36">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="270703437" type="dead_end" x="445.91" y="505.75" incLanes="7745716#1_0" intLanes="" shape="445.96,507.35 445.86,504.15"/>
    <junction id="271359580" type="dead_end" x="421.04" y="634.48" incLanes="30425847#1_0 30425847#1_1" intLanes="" shape="421.10,637.68 420.98,631.28"/>
    <junction id="27557127" type="dead_end" x="781.80" y="345.91" incLanes="" intLanes="" shape="778.81,344.76 784.79,347.06"/>
    <junction id="276419026" type="right_before_left" x="545.84" y="519.02" incLanes="-25363135#1_0 7745711#2_0 25363135#0_0" intLanes=":276419026_0_0 :276419026_1_0 :276419026_2_0 :276419026_3_0 :276419026_4_0 :276419026_5_0" shape="542.84,524.91 549.24,524.69 553.10,520.77 553.17,517.57 548.68,513.49 542.29,513.92">
        <request index="0" response="000000" foes="101000" cont="0"/>
        <request index="1" response="010100" foes="010100" cont="0"/>
        <request index="2" response="000000" foes="010010" cont="0"/>
        <request index="3" response="000001" foes="110001" cont="0"/>
        <request index="4" response="001100" foes="001110" cont="0"/>
        <request index="5" response="001001" foes="001001" cont="0"/>
    </junction>
    <junction id="278878848" type="priority" x="621.16" y="423.87" incLanes="-5724308#1_0" intLanes=":278878848_0_0" shape="621.16,423.87 620.13,426.90 621.16,423.87">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="28142772" type="priority" x="713.04" y="535.45" incLanes="33049438#1_0 33049438#1_1" intLanes=":28142772_0_0 :28142772_0_1" shape="716.12,536.33 710.05,534.29 709.95,534.60 716.04,536.58">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="35651461" type="right_before_left" x="544.79" y="503.28" incLanes="-25363135#0_0 33070760#3_0" intLanes=":35651461_0_0 :35651461_1_0 :35651461_2_0 :35651461_3_0 :35651461_4_0 :35651461_5_0" shape="541.95,508.72 548.33,508.29 547.61,497.51 541.22,497.94 537.68,501.79 537.73,504.99">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="0"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="0"/>
        <request index="5" response="000010" foes="000010" cont="0"/>
    </junction>
    <junction id="36854120" type="priority" x="834.57" y="664.35" incLanes="-47328513_0" intLanes=":36854120_0_0" shape="834.57,664.35 831.46,663.62 834.57,664.35">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="43242031" type="right_before_left" x="537.52" y="395.68" incLanes="-33070760#2_0" intLanes=":43242031_0_0" shape="537.52,395.68 534.33,395.90 537.52,395.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="43242035" type="priority" x="728.68" y="460.99" incLanes="5724308#2_0 29136063#2_0 29136063#2_1" intLanes=":43242035_0_0 :43242035_1_0 :43242035_2_0 :43242035_3_0 :43242035_3_1" shape="734.05,455.20 728.00,453.12 722.93,455.58 720.81,461.62 723.25,466.72 729.29,468.86">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="43242043" type="priority" x="737.34" y="463.36" incLanes="33049438#0_0 33049438#0_1" intLanes=":43242043_0_0 :43242043_0_1" shape="740.37,464.38 734.39,462.12 734.27,462.45 740.33,464.49">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="440696683" type="dead_end" x="829.97" y="703.98" incLanes="" intLanes="" shape="831.13,701.00 828.81,706.96"/>
    <junction id="467011002" type="priority" x="550.07" y="661.50" incLanes="8034799#5_0 -39085064_0 -8034799#6_0" intLanes=":467011002_0_0 :467011002_9_0 :467011002_10_0 :467011002_3_0 :467011002_4_0 :467011002_5_0 :467011002_6_0 :467011002_7_0 :467011002_11_0" shape="547.07,666.60 553.46,666.35 554.90,664.92 555.19,658.53 553.12,656.94 546.72,657.15">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="467011004" type="priority" x="652.81" y="670.46" incLanes="39085064_0" intLanes=":467011004_0_0 :467011004_1_0" shape="657.20,667.65 651.16,665.52 649.18,666.72 648.30,673.06">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="602783338" type="priority" x="830.61" y="681.14" incLanes="47328513_0" intLanes=":602783338_0_0" shape="830.61,681.14 833.72,681.87 830.61,681.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="62004677" type="right_before_left" x="657.49" y="524.20" incLanes="7745711#0_0 9363503#1_0" intLanes=":62004677_0_0 :62004677_1_0" shape="662.47,526.46 662.89,523.29 660.00,519.34 656.85,518.77 652.62,522.30 652.43,525.50">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="634580664" type="priority" x="520.03" y="503.65" incLanes="7745716#0_0" intLanes=":634580664_0_0" shape="520.20,505.25 520.15,502.05 519.84,502.05 519.93,505.25">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="70936994" type="right_before_left" x="672.50" y="441.30" incLanes="-5724308#2_0 5724308#1_0" intLanes=":70936994_0_0 :70936994_1_0 :70936994_2_0 :70936994_3_0 :70936994_4_0 :70936994_5_0" shape="677.23,446.35 679.34,440.31 668.66,436.62 666.60,442.68 669.59,448.39 672.74,448.96">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="0"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="0"/>
        <request index="5" response="000010" foes="000010" cont="0"/>
    </junction>
    <junction id="cluster_104171179_28142770_28298581_28298587" type="traffic_light" x="671.02" y="639.20" incLanes="166445407_0 166445407_1 166445405_0 166445405_1 166445412_0 166445412_1 4314834#3_0 4314834#3_1" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_0_1 :cluster_104171179_28142770_28298581_28298587_2_0 :cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_10_0 :cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_7_0 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_8_1" shape="681.18,653.36 683.28,647.32 684.88,630.27 666.80,623.64 657.15,626.44 653.75,646.38 656.36,650.82 662.40,652.95">
        <request index="0" response="1110001000" foes="1111001000" cont="0"/>
        <request index="1" response="1110001000" foes="1111001000" cont="0"/>
        <request index="2" response="1100001000" foes="1100011000" cont="0"/>
        <request index="3" response="1100000000" foes="1101000111" cont="0"/>
        <request index="4" response="1100000100" foes="1100000100" cont="1"/>
        <request index="5" response="1100000000" foes="1100000000" cont="0"/>
        <request index="6" response="0000001011" foes="0000001011" cont="1"/>
        <request index="7" response="0000000000" foes="0000000011" cont="0"/>
        <request index="8" response="0000000000" foes="0000111111" cont="0"/>
        <request index="9" response="0000000000" foes="0000111111" cont="0"/>
    </junction>
    <junction id="cluster_26153656_34673725" type="priority" x="548.94" y="626.67" incLanes="8034799#6_0 30425847#0_0 30425847#0_1 25363135#2_0" intLanes=":cluster_26153656_34673725_0_0 :cluster_26153656_34673725_1_0 :cluster_26153656_34673725_2_0 :cluster_26153656_34673725_3_0 :cluster_26153656_34673725_4_0 :cluster_26153656_34673725_5_0 :cluster_26153656_34673725_5_1 :cluster_26153656_34673725_7_0 :cluster_26153656_34673725_8_0 :cluster_26153656_34673725_9_0 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_11_0 :cluster_26153656_34673725_12_0" shape="546.14,639.71 552.54,639.50 556.40,635.64 556.81,618.16 551.82,614.04 545.42,614.20 541.78,629.06 541.85,635.46">
        <request index="0"  response="0000001100000" foes="0000001100000" cont="0"/>
        <request index="1"  response="0000011100000" foes="1100011100000" cont="0"/>
        <request index="2"  response="0010011100000" foes="0010111100000" cont="0"/>
        <request index="3"  response="0010000010000" foes="0010000010000" cont="0"/>
        <request index="4"  response="0000000000000" foes="0010000001000" cont="0"/>
        <request index="5"  response="0000000000000" foes="0110000000111" cont="0"/>
        <request index="6"  response="0000000000000" foes="0110000000111" cont="0"/>
        <request index="7"  response="0000000000000" foes="1110000000110" cont="0"/>
        <request index="8"  response="0000000000100" foes="0000000000100" cont="0"/>
        <request index="9"  response="0000000000000" foes="0000000000000" cont="0"/>
        <request index="10" response="0000011110000" foes="0000011111100" cont="0"/>
        <request index="11" response="0000011100010" foes="0000011100010" cont="0"/>
        <request index="12" response="0000010000010" foes="0000010000010" cont="0"/>
    </junction>

    <junction id=":1356130757_9_0" type="internal" x="546.77" y="570.61" incLanes=":1356130757_2_0 -121068757_0 25363135#1_0" intLanes=":1356130757_3_0 :1356130757_7_0"/>
    <junction id=":1356130757_10_0" type="internal" x="548.37" y="565.49" incLanes=":1356130757_4_0 -25363135#2_0" intLanes=":1356130757_0_0 :1356130757_1_0 :1356130757_7_0 :1356130757_8_0"/>
    <junction id=":1356130757_11_0" type="internal" x="548.16" y="563.53" incLanes=":1356130757_5_0 -121068757_0 -25363135#2_0" intLanes=":1356130757_1_0 :1356130757_6_0"/>
    <junction id=":264778809_9_0" type="internal" x="541.79" y="473.28" incLanes=":264778809_1_0 33070760#2_0" intLanes=":264778809_4_0 :264778809_5_0 :264778809_6_0 :264778809_7_0"/>
    <junction id=":264778809_10_0" type="internal" x="542.09" y="475.33" incLanes=":264778809_2_0 -24396404_0 33070760#2_0" intLanes=":264778809_3_0 :264778809_7_0"/>
    <junction id=":264778809_11_0" type="internal" x="543.21" y="468.20" incLanes=":264778809_8_0 -24396404_0 -33070760#3_0" intLanes=":264778809_0_0 :264778809_4_0"/>
    <junction id=":467011002_9_0" type="internal" x="549.18" y="663.26" incLanes=":467011002_1_0 -8034799#6_0" intLanes=":467011002_4_0 :467011002_5_0 :467011002_6_0 :467011002_7_0"/>
    <junction id=":467011002_10_0" type="internal" x="549.42" y="665.31" incLanes=":467011002_2_0 -39085064_0 -8034799#6_0" intLanes=":467011002_3_0 :467011002_7_0"/>
    <junction id=":467011002_11_0" type="internal" x="550.76" y="658.22" incLanes=":467011002_8_0 -39085064_0 8034799#5_0" intLanes=":467011002_0_0 :467011002_4_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_10_0" type="internal" x="674.18" y="631.49" incLanes=":cluster_104171179_28142770_28298581_28298587_4_0 166445407_1 166445412_0 4314834#3_0 4314834#3_1" intLanes=":cluster_104171179_28142770_28298581_28298587_2_0 :cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_8_1"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_11_0" type="internal" x="657.63" y="640.28" incLanes=":cluster_104171179_28142770_28298581_28298587_6_0 166445405_1 166445407_0 166445407_1 4314834#3_0" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_0_1 :cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_7_0"/>

    <connection from="-121068757" to="-25363135#1" fromLane="0" toLane="0" via=":1356130757_6_0" dir="r" state="m"/>
    <connection from="-121068757" to="25363135#2" fromLane="0" toLane="0" via=":1356130757_7_0" dir="l" state="m"/>
    <connection from="-121068757" to="121068757" fromLane="0" toLane="0" via=":1356130757_8_0" dir="t" state="m"/>
    <connection from="-121068763" to="121068763" fromLane="0" toLane="0" via=":1356130767_0_0" dir="t" state="M"/>
    <connection from="-121068764" to="166445412" fromLane="0" toLane="0" via=":1356130728_0_0" dir="r" state="m"/>
    <connection from="-121068764" to="121068764" fromLane="0" toLane="0" via=":1356130728_1_0" dir="t" state="m"/>
    <connection from="-121068765" to="9363503#1" fromLane="0" toLane="0" via=":1356130740_2_0" dir="l" state="m"/>
    <connection from="-121068765" to="121068765" fromLane="0" toLane="0" via=":1356130740_3_0" dir="t" state="m"/>
    <connection from="-122351619" to="8034799#5" fromLane="0" toLane="0" via=":1367507447_0_0" dir="l" state="M"/>
    <connection from="-122351619" to="122351619" fromLane="0" toLane="0" via=":1367507447_1_0" dir="t" state="m"/>
    <connection from="-24396404" to="33070760#3" fromLane="0" toLane="0" via=":264778809_3_0" dir="r" state="m"/>
    <connection from="-24396404" to="-33070760#2" fromLane="0" toLane="0" via=":264778809_4_0" dir="l" state="m"/>
    <connection from="-24396404" to="24396404" fromLane="0" toLane="0" via=":264778809_5_0" dir="t" state="m"/>
    <connection from="-25363135#0" to="7745716#0" fromLane="0" toLane="0" via=":35651461_0_0" dir="r" state="M"/>
    <connection from="-25363135#0" to="-33070760#3" fromLane="0" toLane="0" via=":35651461_1_0" dir="s" state="M"/>
    <connection from="-25363135#0" to="25363135#0" fromLane="0" toLane="0" via=":35651461_2_0" dir="t" state="="/>
    <connection from="-25363135#1" to="-25363135#0" fromLane="0" toLane="0" via=":276419026_0_0" dir="s" state="M"/>
    <connection from="-25363135#1" to="25363135#1" fromLane="0" toLane="0" via=":276419026_1_0" dir="t" state="="/>
    <connection from="-25363135#2" to="121068757" fromLane="0" toLane="0" via=":1356130757_0_0" dir="r" state="M"/>
    <connection from="-25363135#2" to="-25363135#1" fromLane="0" toLane="0" via=":1356130757_1_0" dir="s" state="M"/>
    <connection from="-25363135#2" to="25363135#2" fromLane="0" toLane="0" via=":1356130757_2_0" dir="t" state="m"/>
    <connection from="-33070760#2" to="33070760#2" fromLane="0" toLane="0" via=":43242031_0_0" dir="t" state="M"/>
    <connection from="-33070760#3" to="-33070760#2" fromLane="0" toLane="0" via=":264778809_0_0" dir="s" state="M"/>
    <connection from="-33070760#3" to="24396404" fromLane="0" toLane="0" via=":264778809_1_0" dir="l" state="m"/>
    <connection from="-33070760#3" to="33070760#3" fromLane="0" toLane="0" via=":264778809_2_0" dir="t" state="m"/>
    <connection from="-39085064" to="-8034799#5" fromLane="0" toLane="0" via=":467011002_3_0" dir="r" state="m"/>
    <connection from="-39085064" to="8034799#6" fromLane="0" toLane="0" via=":467011002_4_0" dir="l" state="m"/>
    <connection from="-39085064" to="39085064" fromLane="0" toLane="0" via=":467011002_5_0" dir="t" state="m"/>
    <connection from="-47328513" to="47328513" fromLane="0" toLane="0" via=":36854120_0_0" dir="t" state="M"/>
    <connection from="-5724308#1" to="5724308#1" fromLane="0" toLane="0" via=":278878848_0_0" dir="t" state="M"/>
    <connection from="-5724308#2" to="9363503#0" fromLane="0" toLane="0" via=":70936994_0_0" dir="r" state="M"/>
    <connection from="-5724308#2" to="-5724308#1" fromLane="0" toLane="0" via=":70936994_1_0" dir="s" state="M"/>
    <connection from="-5724308#2" to="5724308#2" fromLane="0" toLane="0" via=":70936994_2_0" dir="t" state="="/>
    <connection from="-8034799#5" to="122351619" fromLane="0" toLane="0" via=":1367507447_2_0" dir="r" state="M"/>
    <connection from="-8034799#5" to="8034799#5" fromLane="0" toLane="0" via=":1367507447_3_0" dir="t" state="m"/>
    <connection from="-8034799#6" to="39085064" fromLane="0" toLane="0" via=":467011002_6_0" dir="r" state="M"/>
    <connection from="-8034799#6" to="-8034799#5" fromLane="0" toLane="0" via=":467011002_7_0" dir="s" state="M"/>
    <connection from="-8034799#6" to="8034799#6" fromLane="0" toLane="0" via=":467011002_8_0" dir="t" state="m"/>
    <connection from="121068757" to="-121068757" fromLane="0" toLane="0" via=":1356130762_0_0" dir="t" state="M"/>
    <connection from="121068763" to="29136063#1" fromLane="0" toLane="0" via=":1356130769_0_0" dir="r" state="m"/>
    <connection from="121068763" to="-121068763" fromLane="0" toLane="0" via=":1356130769_1_0" dir="t" state="m"/>
    <connection from="121068764" to="-121068764" fromLane="0" toLane="0" via=":1356130749_0_0" dir="t" state="M"/>
    <connection from="121068765" to="-121068765" fromLane="0" toLane="0" via=":1356130726_0_0" dir="t" state="M"/>
    <connection from="122351619" to="-122351619" fromLane="0" toLane="0" via=":1367507446_0_0" dir="t" state="M"/>
    <connection from="166445405" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_3_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="3" dir="l" state="o"/>
    <connection from="166445405" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_4_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="4" dir="t" state="o"/>
    <connection from="166445406" to="166445405" fromLane="0" toLane="0" via=":1778997184_0_0" dir="s" state="M"/>
    <connection from="166445406" to="166445405" fromLane="1" toLane="1" via=":1778997184_0_1" dir="s" state="M"/>
    <connection from="166445407" to="30425847#0" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_0_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="0" dir="s" state="o"/>
    <connection from="166445407" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_0_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="1" dir="s" state="o"/>
    <connection from="166445407" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_2_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="2" dir="l" state="o"/>
    <connection from="166445412" to="29136063#0" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_5_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="5" dir="r" state="o"/>
    <connection from="166445412" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_6_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="6" dir="t" state="o"/>
    <connection from="23209601#3" to="121068764" fromLane="0" toLane="0" via=":1356130728_2_0" dir="r" state="M"/>
    <connection from="23209601#3" to="166445412" fromLane="0" toLane="0" via=":1356130728_3_0" dir="s" state="M"/>
    <connection from="23209601#3" to="166445412" fromLane="1" toLane="1" via=":1356130728_3_1" dir="s" state="M"/>
    <connection from="24396404" to="7745711#2" fromLane="0" toLane="0" via=":264778811_2_0" dir="l" state="m"/>
    <connection from="24396404" to="-24396404" fromLane="0" toLane="0" via=":264778811_3_0" dir="t" state="m"/>
    <connection from="25363135#0" to="25363135#1" fromLane="0" toLane="0" via=":276419026_4_0" dir="s" state="="/>
    <connection from="25363135#0" to="-25363135#0" fromLane="0" toLane="0" via=":276419026_5_0" dir="t" state="="/>
    <connection from="25363135#1" to="25363135#2" fromLane="0" toLane="0" via=":1356130757_3_0" dir="s" state="M"/>
    <connection from="25363135#1" to="121068757" fromLane="0" toLane="0" via=":1356130757_4_0" dir="l" state="m"/>
    <connection from="25363135#1" to="-25363135#1" fromLane="0" toLane="0" via=":1356130757_5_0" dir="t" state="m"/>
    <connection from="25363135#2" to="23209601#3" fromLane="0" toLane="0" via=":cluster_26153656_34673725_9_0" dir="r" state="M"/>
    <connection from="25363135#2" to="-8034799#6" fromLane="0" toLane="0" via=":cluster_26153656_34673725_10_0" dir="s" state="m"/>
    <connection from="25363135#2" to="30425847#1" fromLane="0" toLane="1" via=":cluster_26153656_34673725_11_0" dir="l" state="m"/>
    <connection from="25363135#2" to="-25363135#2" fromLane="0" toLane="0" via=":cluster_26153656_34673725_12_0" dir="t" state="m"/>
    <connection from="29136063#0" to="-121068763" fromLane="0" toLane="0" via=":1356130769_2_0" dir="r" state="M"/>
    <connection from="29136063#0" to="29136063#1" fromLane="0" toLane="0" via=":1356130769_3_0" dir="s" state="M"/>
    <connection from="29136063#0" to="29136063#1" fromLane="1" toLane="1" via=":1356130769_3_1" dir="s" state="M"/>
    <connection from="29136063#1" to="7745711#0" fromLane="0" toLane="0" via=":26154200_0_0" dir="r" state="M"/>
    <connection from="29136063#1" to="29136063#2" fromLane="0" toLane="0" via=":26154200_1_0" dir="s" state="M"/>
    <connection from="29136063#1" to="29136063#2" fromLane="1" toLane="1" via=":26154200_1_1" dir="s" state="M"/>
    <connection from="29136063#2" to="-5724308#2" fromLane="0" toLane="0" via=":43242035_2_0" dir="r" state="M"/>
    <connection from="29136063#2" to="29136063#3" fromLane="0" toLane="0" via=":43242035_3_0" dir="s" state="M"/>
    <connection from="29136063#2" to="29136063#3" fromLane="1" toLane="1" via=":43242035_3_1" dir="s" state="M"/>
    <connection from="30425847#0" to="-8034799#6" fromLane="0" toLane="0" via=":cluster_26153656_34673725_4_0" dir="r" state="M"/>
    <connection from="30425847#0" to="30425847#1" fromLane="0" toLane="0" via=":cluster_26153656_34673725_5_0" dir="s" state="M"/>
    <connection from="30425847#0" to="30425847#1" fromLane="1" toLane="1" via=":cluster_26153656_34673725_5_1" dir="s" state="M"/>
    <connection from="30425847#0" to="-25363135#2" fromLane="1" toLane="0" via=":cluster_26153656_34673725_7_0" dir="l" state="M"/>
    <connection from="30425847#0" to="23209601#3" fromLane="1" toLane="1" via=":cluster_26153656_34673725_8_0" dir="t" state="m"/>
    <connection from="33049438#0" to="33049438#1" fromLane="0" toLane="0" via=":43242043_0_0" dir="s" state="M"/>
    <connection from="33049438#0" to="33049438#1" fromLane="1" toLane="1" via=":43242043_0_1" dir="s" state="M"/>
    <connection from="33049438#1" to="166445406" fromLane="0" toLane="0" via=":28142772_0_0" dir="s" state="M"/>
    <connection from="33049438#1" to="166445406" fromLane="1" toLane="1" via=":28142772_0_1" dir="s" state="M"/>
    <connection from="33070760#2" to="24396404" fromLane="0" toLane="0" via=":264778809_6_0" dir="r" state="M"/>
    <connection from="33070760#2" to="33070760#3" fromLane="0" toLane="0" via=":264778809_7_0" dir="s" state="M"/>
    <connection from="33070760#2" to="-33070760#2" fromLane="0" toLane="0" via=":264778809_8_0" dir="t" state="m"/>
    <connection from="33070760#3" to="25363135#0" fromLane="0" toLane="0" via=":35651461_3_0" dir="s" state="M"/>
    <connection from="33070760#3" to="7745716#0" fromLane="0" toLane="0" via=":35651461_4_0" dir="l" state="="/>
    <connection from="33070760#3" to="-33070760#3" fromLane="0" toLane="0" via=":35651461_5_0" dir="t" state="="/>
    <connection from="39085064" to="4314834#3" fromLane="0" toLane="0" via=":467011004_0_0" dir="r" state="M"/>
    <connection from="39085064" to="-39085064" fromLane="0" toLane="0" via=":467011004_1_0" dir="t" state="M"/>
    <connection from="4314834#3" to="30425847#0" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_7_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="7" dir="r" state="O"/>
    <connection from="4314834#3" to="29136063#0" fromLane="0" toLane="0" via=":cluster_104171179_28142770_28298581_28298587_8_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="8" dir="s" state="O"/>
    <connection from="4314834#3" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_8_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="9" dir="s" state="O"/>
    <connection from="47328513" to="-47328513" fromLane="0" toLane="0" via=":602783338_0_0" dir="t" state="M"/>
    <connection from="5724308#1" to="5724308#2" fromLane="0" toLane="0" via=":70936994_3_0" dir="s" state="M"/>
    <connection from="5724308#1" to="9363503#0" fromLane="0" toLane="0" via=":70936994_4_0" dir="l" state="="/>
    <connection from="5724308#1" to="-5724308#1" fromLane="0" toLane="0" via=":70936994_5_0" dir="t" state="="/>
    <connection from="5724308#2" to="29136063#3" fromLane="0" toLane="0" via=":43242035_0_0" dir="r" state="m"/>
    <connection from="5724308#2" to="-5724308#2" fromLane="0" toLane="0" via=":43242035_1_0" dir="t" state="m"/>
    <connection from="61734682#3" to="166445407" fromLane="0" toLane="0" via=":1778997188_0_0" dir="s" state="M"/>
    <connection from="61734682#3" to="166445407" fromLane="1" toLane="1" via=":1778997188_0_1" dir="s" state="M"/>
    <connection from="7745711#0" to="7745711#1" fromLane="0" toLane="0" via=":62004677_0_0" dir="s" state="M"/>
    <connection from="7745711#1" to="7745711#2" fromLane="0" toLane="0" via=":264778811_0_0" dir="s" state="M"/>
    <connection from="7745711#1" to="-24396404" fromLane="0" toLane="0" via=":264778811_1_0" dir="l" state="M"/>
    <connection from="7745711#2" to="25363135#1" fromLane="0" toLane="0" via=":276419026_2_0" dir="r" state="M"/>
    <connection from="7745711#2" to="-25363135#0" fromLane="0" toLane="0" via=":276419026_3_0" dir="l" state="="/>
    <connection from="7745716#0" to="7745716#1" fromLane="0" toLane="0" via=":634580664_0_0" dir="s" state="M"/>
    <connection from="8034799#5" to="8034799#6" fromLane="0" toLane="0" via=":467011002_0_0" dir="s" state="M"/>
    <connection from="8034799#5" to="39085064" fromLane="0" toLane="0" via=":467011002_1_0" dir="l" state="m"/>
    <connection from="8034799#5" to="-8034799#5" fromLane="0" toLane="0" via=":467011002_2_0" dir="t" state="m"/>
    <connection from="8034799#6" to="30425847#1" fromLane="0" toLane="0" via=":cluster_26153656_34673725_0_0" dir="r" state="m"/>
    <connection from="8034799#6" to="-25363135#2" fromLane="0" toLane="0" via=":cluster_26153656_34673725_1_0" dir="s" state="m"/>
    <connection from="8034799#6" to="23209601#3" fromLane="0" toLane="1" via=":cluster_26153656_34673725_2_0" dir="l" state="m"/>
    <connection from="8034799#6" to="-8034799#6" fromLane="0" toLane="0" via=":cluster_26153656_34673725_3_0" dir="t" state="m"/>
    <connection from="9363503#0" to="9363503#1" fromLane="0" toLane="0" via=":1356130740_0_0" dir="s" state="M"/>
    <connection from="9363503#0" to="121068765" fromLane="0" toLane="0" via=":1356130740_1_0" dir="l" state="M"/>
    <connection from="9363503#1" to="7745711#1" fromLane="0" toLane="0" via=":62004677_1_0" dir="l" state="="/>

    <connection from=":1356130726_0" to="-121068765" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130728_0" to="166445412" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130728_1" to="121068764" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130728_2" to="121068764" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130728_3" to="166445412" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130728_3" to="166445412" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1356130740_0" to="9363503#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130740_1" to="121068765" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356130740_2" to="9363503#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356130740_3" to="121068765" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130749_0" to="-121068764" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130757_0" to="121068757" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130757_1" to="-25363135#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_2" to="25363135#2" fromLane="0" toLane="0" via=":1356130757_9_0" dir="t" state="m"/>
    <connection from=":1356130757_9" to="25363135#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130757_3" to="25363135#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_4" to="121068757" fromLane="0" toLane="0" via=":1356130757_10_0" dir="l" state="m"/>
    <connection from=":1356130757_10" to="121068757" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356130757_5" to="-25363135#1" fromLane="0" toLane="0" via=":1356130757_11_0" dir="t" state="m"/>
    <connection from=":1356130757_11" to="-25363135#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130757_6" to="-25363135#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130757_7" to="25363135#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356130757_8" to="121068757" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130762_0" to="-121068757" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130767_0" to="121068763" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130769_0" to="29136063#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130769_1" to="-121068763" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130769_2" to="-121068763" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130769_3" to="29136063#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130769_3" to="29136063#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1367507446_0" to="-122351619" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1367507447_0" to="8034799#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1367507447_1" to="122351619" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1367507447_2" to="122351619" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1367507447_3" to="8034799#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1778997184_0" to="166445405" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1778997184_0" to="166445405" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1778997188_0" to="166445407" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1778997188_0" to="166445407" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":26154200_0" to="7745711#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26154200_1" to="29136063#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26154200_1" to="29136063#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":264778809_0" to="-33070760#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_1" to="24396404" fromLane="0" toLane="0" via=":264778809_9_0" dir="l" state="m"/>
    <connection from=":264778809_9" to="24396404" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":264778809_2" to="33070760#3" fromLane="0" toLane="0" via=":264778809_10_0" dir="t" state="m"/>
    <connection from=":264778809_10" to="33070760#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":264778809_3" to="33070760#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":264778809_4" to="-33070760#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":264778809_5" to="24396404" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":264778809_6" to="24396404" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":264778809_7" to="33070760#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_8" to="-33070760#2" fromLane="0" toLane="0" via=":264778809_11_0" dir="t" state="m"/>
    <connection from=":264778809_11" to="-33070760#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":264778811_0" to="7745711#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778811_1" to="-24396404" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":264778811_2" to="7745711#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":264778811_3" to="-24396404" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":276419026_0" to="-25363135#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_1" to="25363135#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":276419026_2" to="25363135#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":276419026_3" to="-25363135#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":276419026_4" to="25363135#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_5" to="-25363135#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":278878848_0" to="5724308#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":28142772_0" to="166445406" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28142772_0" to="166445406" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":35651461_0" to="7745716#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":35651461_1" to="-33070760#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_2" to="25363135#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":35651461_3" to="25363135#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_4" to="7745716#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":35651461_5" to="-33070760#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":36854120_0" to="47328513" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":43242031_0" to="33070760#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":43242035_0" to="29136063#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":43242035_1" to="-5724308#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":43242035_2" to="-5724308#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":43242035_3" to="29136063#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242035_3" to="29136063#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":43242043_0" to="33049438#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242043_0" to="33049438#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":467011002_0" to="8034799#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_1" to="39085064" fromLane="0" toLane="0" via=":467011002_9_0" dir="l" state="m"/>
    <connection from=":467011002_9" to="39085064" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":467011002_2" to="-8034799#5" fromLane="0" toLane="0" via=":467011002_10_0" dir="t" state="m"/>
    <connection from=":467011002_10" to="-8034799#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467011002_3" to="-8034799#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":467011002_4" to="8034799#6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":467011002_5" to="39085064" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467011002_6" to="39085064" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":467011002_7" to="-8034799#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_8" to="8034799#6" fromLane="0" toLane="0" via=":467011002_11_0" dir="t" state="m"/>
    <connection from=":467011002_11" to="8034799#6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467011004_0" to="4314834#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":467011004_1" to="-39085064" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":602783338_0" to="-47328513" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":62004677_0" to="7745711#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62004677_1" to="7745711#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":634580664_0" to="7745716#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_0" to="9363503#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":70936994_1" to="-5724308#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_2" to="5724308#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":70936994_3" to="5724308#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_4" to="9363503#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":70936994_5" to="-5724308#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_0" to="30425847#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_0" to="30425847#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_2" to="29136063#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_3" to="30425847#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_4" to="29136063#0" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_10_0" dir="t" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_10" to="29136063#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_5" to="29136063#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_6" to="30425847#0" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_11_0" dir="t" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_11" to="30425847#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_7" to="30425847#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_8" to="29136063#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_8" to="29136063#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_0" to="30425847#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_1" to="-25363135#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_2" to="23209601#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_3" to="-8034799#6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_26153656_34673725_4" to="-8034799#6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_5" to="30425847#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_5" to="30425847#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_7" to="-25363135#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_8" to="23209601#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_26153656_34673725_9" to="23209601#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_10" to="-8034799#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_11" to="30425847#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_12" to="-25363135#2" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
