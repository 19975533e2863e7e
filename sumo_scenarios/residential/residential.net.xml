<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T09:26:45.143577+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="residential.nod.xml"/>
        <edge-files value="residential.edg.xml"/>
        <type-files value="residential.typ.xml"/>
    </input>

    <output>
        <output-file value=".residential.9fci9g7s.net.xml.tmp"/>
    </output>

    <processing>
        <geometry.remove value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.junctions.radius value="15"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="8"/>
        <junctions.internal-link-detail value="12"/>
        <junctions.limit-turn-speed value="5.5"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="8" junctionLinkDetail="12" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-25.00,-32.00,690.00,470.00" origBoundary="-25.00,-32.00,690.00,470.00" projParameter="!"/>

    <type id="res_parking" priority="2" numLanes="2" speed="13.89" width="3.50">
        <laneType index="0" allow="custom1" width="2.50"/>
        <laneType index="1" disallow="pedestrian custom1"/>
    </type>
    <type id="res_street" priority="1" numLanes="1" speed="13.89" disallow="pedestrian custom1" width="3.50"/>

    <edge id=":c1_0" function="internal">
        <lane id=":c1_0_0" index="0" disallow="pedestrian custom1" speed="11.74" length="30.06" width="3.50" shape="148.25,245.78 148.11,242.45 147.68,239.41 146.97,236.68 145.97,234.24 144.69,232.10 143.12,230.25 141.27,228.70 139.14,227.45 136.71,226.50 134.01,225.85 131.02,225.49"/>
    </edge>
    <edge id=":c1_1" function="internal">
        <lane id=":c1_1_0" index="0" disallow="pedestrian custom1" speed="13.89" length="42.06" width="3.50" shape="148.25,245.78 148.25,203.72"/>
    </edge>
    <edge id=":c1_2" function="internal">
        <lane id=":c1_2_0" index="0" disallow="pedestrian custom1" speed="12.78" length="35.56" width="3.50" shape="148.25,245.78 148.42,241.88 148.93,238.32 149.78,235.11 150.96,232.25 152.49,229.72 154.36,227.55 156.56,225.72 159.11,224.23 161.99,223.09 165.21,222.29 168.78,221.84"/>
    </edge>
    <edge id=":c1_3" function="internal">
        <lane id=":c1_3_0" index="0" allow="custom1" speed="13.89" length="38.47" width="2.50" shape="169.26,228.32 166.34,228.51 163.08,228.66 159.55,228.78 155.82,228.87 151.98,228.92 148.10,228.93 144.26,228.92 140.54,228.86 137.00,228.77 133.74,228.64 130.82,228.48"/>
    </edge>
    <edge id=":c1_4" function="internal">
        <lane id=":c1_4_0" index="0" disallow="pedestrian custom1" speed="11.81" length="6.07" width="3.50" shape="169.04,225.33 166.04,225.71 163.32,226.39 163.09,226.48"/>
    </edge>
    <edge id=":c1_5" function="internal">
        <lane id=":c1_5_0" index="0" disallow="pedestrian custom1" speed="13.89" length="38.04" width="3.50" shape="169.04,225.33 166.13,225.51 162.89,225.67 159.40,225.79 155.73,225.87 151.94,225.93 148.12,225.94 144.33,225.92 140.66,225.87 137.17,225.78 133.93,225.65 131.02,225.49"/>
    </edge>
    <edge id=":c1_6" function="internal">
        <lane id=":c1_6_0" index="0" disallow="pedestrian custom1" speed="11.99" length="7.60" width="3.50" shape="169.04,225.33 165.43,225.41 162.17,225.08 161.48,224.90"/>
    </edge>
    <edge id=":c1_14" function="internal">
        <lane id=":c1_14_0" index="0" disallow="pedestrian custom1" speed="11.81" length="24.12" width="3.50" shape="163.09,226.48 160.89,227.36 158.75,228.63 156.89,230.20 155.32,232.06 154.04,234.21 153.04,236.66 152.32,239.40 151.89,242.44 151.75,245.78"/>
    </edge>
    <edge id=":c1_15" function="internal">
        <lane id=":c1_15_0" index="0" disallow="pedestrian custom1" speed="11.99" length="27.39" width="3.50" shape="161.48,224.90 159.25,224.34 156.67,223.19 154.43,221.64 152.54,219.67 151.00,217.30 149.80,214.52 148.94,211.33 148.42,207.73 148.25,203.72"/>
    </edge>
    <edge id=":c1_7" function="internal">
        <lane id=":c1_7_0" index="0" disallow="pedestrian custom1" speed="10.96" length="28.99" width="3.50" shape="151.75,203.72 151.89,207.08 152.31,210.09 153.02,212.76 154.00,215.09 155.27,217.08 156.82,218.73 158.64,220.03 160.76,221.00 163.15,221.62 165.82,221.90 168.78,221.84"/>
    </edge>
    <edge id=":c1_8" function="internal">
        <lane id=":c1_8_0" index="0" disallow="pedestrian custom1" speed="13.89" length="42.06" width="3.50" shape="151.75,203.72 151.75,245.78"/>
    </edge>
    <edge id=":c1_9" function="internal">
        <lane id=":c1_9_0" index="0" disallow="pedestrian custom1" speed="12.03" length="35.00" width="3.50" shape="151.75,203.72 151.58,207.73 151.06,211.33 150.21,214.52 149.01,217.31 147.47,219.70 145.58,221.68 143.35,223.25 140.78,224.42 137.87,225.18 134.62,225.54 131.02,225.49"/>
    </edge>
    <edge id=":c1_10" function="internal">
        <lane id=":c1_10_0" index="0" allow="custom1" speed="13.89" length="37.12" width="2.50" shape="131.45,219.00 134.34,219.17 137.52,219.29 140.92,219.38 144.49,219.44 148.15,219.46 151.85,219.44 155.52,219.39 159.08,219.31 162.49,219.19 165.66,219.03 168.55,218.85"/>
    </edge>
    <edge id=":c1_11" function="internal">
        <lane id=":c1_11_0" index="0" disallow="pedestrian custom1" speed="11.00" length="6.58" width="3.50" shape="131.25,222.00 134.20,222.03 136.87,221.73 137.78,221.48"/>
    </edge>
    <edge id=":c1_12" function="internal">
        <lane id=":c1_12_0" index="0" disallow="pedestrian custom1" speed="13.89" length="37.55" width="3.50" shape="131.25,222.00 134.15,222.16 137.36,222.29 140.80,222.38 144.42,222.43 148.14,222.45 151.89,222.43 155.61,222.38 159.23,222.30 162.67,222.18 165.88,222.02 168.78,221.84"/>
    </edge>
    <edge id=":c1_13" function="internal">
        <lane id=":c1_13_0" index="0" disallow="pedestrian custom1" speed="12.72" length="6.69" width="3.50" shape="131.25,222.00 134.81,222.42 137.83,223.14"/>
    </edge>
    <edge id=":c1_16" function="internal">
        <lane id=":c1_16_0" index="0" disallow="pedestrian custom1" speed="11.00" length="22.46" width="3.50" shape="137.78,221.48 139.26,221.09 141.37,220.10 143.19,218.78 144.74,217.12 146.00,215.12 146.99,212.78 147.69,210.10 148.11,207.08 148.25,203.72"/>
    </edge>
    <edge id=":c1_17" function="internal">
        <lane id=":c1_17_0" index="0" disallow="pedestrian custom1" speed="12.72" length="28.78" width="3.50" shape="137.83,223.14 138.03,223.19 140.91,224.31 143.45,225.77 145.65,227.59 147.51,229.75 149.04,232.26 150.23,235.12 151.07,238.32 151.58,241.88 151.75,245.78"/>
    </edge>
    <edge id=":c2_0" function="internal">
        <lane id=":c2_0_0" index="0" disallow="pedestrian custom1" speed="11.23" length="30.52" width="3.50" shape="348.25,231.50 348.10,228.11 347.63,225.06 346.86,222.37 345.77,220.02 344.38,218.01 342.67,216.36 340.66,215.05 338.33,214.09 335.70,213.48 332.75,213.21 329.50,213.29"/>
    </edge>
    <edge id=":c2_1" function="internal">
        <lane id=":c2_1_0" index="0" disallow="pedestrian custom1" speed="13.89" length="42.15" width="3.50" shape="348.25,231.50 347.79,189.35"/>
    </edge>
    <edge id=":c2_2" function="internal">
        <lane id=":c2_2_0" index="0" disallow="pedestrian custom1" speed="12.04" length="36.60" width="3.50" shape="348.25,231.50 348.39,227.20 348.82,223.41 349.56,220.13 350.66,217.35 352.12,215.06 353.99,213.23 356.28,211.88 359.02,210.97 362.24,210.50 365.96,210.46 370.22,210.84"/>
    </edge>
    <edge id=":c2_3" function="internal">
        <lane id=":c2_3_0" index="0" allow="custom1" speed="13.89" length="39.72" width="2.50" shape="369.38,217.29 366.45,216.96 363.12,216.67 359.47,216.43 355.60,216.23 351.60,216.08 347.55,215.98 343.54,215.93 339.67,215.94 336.01,216.00 332.67,216.11 329.72,216.28"/>
    </edge>
    <edge id=":c2_4" function="internal">
        <lane id=":c2_4_0" index="0" allow="custom1" speed="13.89" length="14.85" width="2.50" shape="369.38,217.29 365.21,216.55 361.42,215.45 358.02,213.99 355.48,212.46"/>
    </edge>
    <edge id=":c2_5" function="internal">
        <lane id=":c2_5_0" index="0" disallow="pedestrian custom1" speed="10.85" length="7.33" width="3.50" shape="369.77,214.32 366.64,214.07 363.81,214.19 362.47,214.45"/>
    </edge>
    <edge id=":c2_6" function="internal">
        <lane id=":c2_6_0" index="0" disallow="pedestrian custom1" speed="13.89" length="40.33" width="3.50" shape="369.77,214.32 366.82,213.99 363.45,213.70 359.74,213.45 355.80,213.25 351.72,213.10 347.59,213.00 343.50,212.95 339.56,212.95 335.84,213.00 332.46,213.12 329.50,213.29"/>
    </edge>
    <edge id=":c2_7" function="internal">
        <lane id=":c2_7_0" index="0" disallow="pedestrian custom1" speed="13.43" length="6.68" width="3.50" shape="369.77,214.32 366.04,213.65 363.26,212.84"/>
    </edge>
    <edge id=":c2_18" function="internal">
        <lane id=":c2_18_0" index="0" allow="custom1" speed="13.89" length="26.46" width="2.50" shape="355.48,212.46 355.01,212.17 352.38,209.99 350.15,207.46 348.30,204.57 346.84,201.32 345.77,197.71 345.09,193.74 344.79,189.42"/>
    </edge>
    <edge id=":c2_19" function="internal">
        <lane id=":c2_19_0" index="0" disallow="pedestrian custom1" speed="10.85" length="22.15" width="3.50" shape="362.47,214.45 361.28,214.67 359.05,215.51 357.11,216.71 355.47,218.28 354.13,220.20 353.09,222.48 352.35,225.13 351.90,228.13 351.75,231.50"/>
    </edge>
    <edge id=":c2_20" function="internal">
        <lane id=":c2_20_0" index="0" disallow="pedestrian custom1" speed="13.43" length="30.28" width="3.50" shape="363.26,212.84 362.65,212.67 359.61,211.36 356.92,209.73 354.57,207.78 352.58,205.51 350.93,202.92 349.62,200.01 348.66,196.78 348.05,193.23 347.79,189.35"/>
    </edge>
    <edge id=":c2_8" function="internal">
        <lane id=":c2_8_0" index="0" allow="custom1" speed="11.59" length="27.55" width="2.50" shape="354.29,189.21 354.48,192.11 354.94,194.76 355.65,197.18 356.62,199.36 357.84,201.30 359.33,202.99 361.07,204.45 363.06,205.66 365.32,206.64 367.83,207.37 370.60,207.87"/>
    </edge>
    <edge id=":c2_9" function="internal">
        <lane id=":c2_9_0" index="0" allow="custom1" speed="13.60" length="41.44" width="2.50" shape="354.29,189.21 354.18,193.60 353.64,197.60 352.68,201.22 351.30,204.45 349.49,207.29 347.26,209.76 344.60,211.83 341.52,213.52 338.01,214.83 334.08,215.75 329.72,216.28"/>
    </edge>
    <edge id=":c2_10" function="internal">
        <lane id=":c2_10_0" index="0" disallow="pedestrian custom1" speed="12.50" length="31.89" width="3.50" shape="351.29,189.27 351.52,192.62 352.04,195.69 352.87,198.49 353.99,201.00 355.41,203.24 357.13,205.20 359.15,206.89 361.47,208.29 364.09,209.42 367.00,210.27 370.22,210.84"/>
    </edge>
    <edge id=":c2_11" function="internal">
        <lane id=":c2_11_0" index="0" disallow="pedestrian custom1" speed="13.89" length="42.23" width="3.50" shape="351.29,189.27 351.75,231.50"/>
    </edge>
    <edge id=":c2_12" function="internal">
        <lane id=":c2_12_0" index="0" disallow="pedestrian custom1" speed="12.87" length="36.76" width="3.50" shape="351.29,189.27 351.19,193.17 350.72,196.72 349.87,199.93 348.64,202.79 347.03,205.32 345.05,207.50 342.69,209.34 339.96,210.84 336.85,212.00 333.36,212.82 329.50,213.29"/>
    </edge>
    <edge id=":c2_13" function="internal">
        <lane id=":c2_13_0" index="0" allow="custom1" speed="10.95" length="26.62" width="2.50" shape="329.01,206.81 331.81,206.47 334.33,205.88 336.59,205.04 338.57,203.95 340.27,202.62 341.71,201.04 342.87,199.21 343.76,197.13 344.38,194.81 344.72,192.24 344.79,189.42"/>
    </edge>
    <edge id=":c2_14" function="internal">
        <lane id=":c2_14_0" index="0" allow="custom1" speed="13.89" length="41.65" width="2.50" shape="329.01,206.81 332.00,206.64 335.47,206.53 339.31,206.47 343.41,206.48 347.67,206.53 351.98,206.64 356.24,206.80 360.33,207.00 364.16,207.25 367.62,207.54 370.60,207.87"/>
    </edge>
    <edge id=":c2_15" function="internal">
        <lane id=":c2_15_0" index="0" disallow="pedestrian custom1" speed="11.91" length="6.37" width="3.50" shape="329.23,209.80 332.53,209.40 335.49,208.70"/>
    </edge>
    <edge id=":c2_16" function="internal">
        <lane id=":c2_16_0" index="0" disallow="pedestrian custom1" speed="13.89" length="41.04" width="3.50" shape="329.23,209.80 332.21,209.63 335.64,209.52 339.42,209.46 343.45,209.46 347.63,209.52 351.86,209.62 356.04,209.78 360.06,209.98 363.83,210.23 367.25,210.51 370.22,210.84"/>
    </edge>
    <edge id=":c2_17" function="internal">
        <lane id=":c2_17_0" index="0" disallow="pedestrian custom1" speed="12.25" length="8.69" width="3.50" shape="329.23,209.80 333.14,209.70 336.68,210.02 337.88,210.30"/>
    </edge>
    <edge id=":c2_21" function="internal">
        <lane id=":c2_21_0" index="0" disallow="pedestrian custom1" speed="11.91" length="24.93" width="3.50" shape="335.49,208.70 338.14,207.72 340.47,206.44 342.48,204.87 344.17,203.01 345.53,200.86 346.58,198.42 347.30,195.69 347.71,192.67 347.79,189.35"/>
    </edge>
    <edge id=":c2_22" function="internal">
        <lane id=":c2_22_0" index="0" disallow="pedestrian custom1" speed="12.25" length="27.82" width="3.50" shape="337.88,210.30 339.84,210.75 342.63,211.89 345.05,213.45 347.10,215.42 348.77,217.81 350.08,220.61 351.01,223.83 351.56,227.46 351.75,231.50"/>
    </edge>
    <edge id=":c3_0" function="internal">
        <lane id=":c3_0_0" index="0" disallow="pedestrian custom1" speed="12.19" length="30.87" width="3.50" shape="503.25,250.60 503.10,247.27 502.67,244.22 501.94,241.45 500.92,238.96 499.61,236.74 498.01,234.80 496.12,233.14 493.93,231.75 491.46,230.65 488.69,229.82 485.63,229.27"/>
    </edge>
    <edge id=":c3_1" function="internal">
        <lane id=":c3_1_0" index="0" disallow="pedestrian custom1" speed="13.89" length="42.10" width="3.50" shape="503.25,250.60 503.25,208.50"/>
    </edge>
    <edge id=":c3_2" function="internal">
        <lane id=":c3_2_0" index="0" disallow="pedestrian custom1" speed="12.25" length="34.56" width="3.50" shape="503.25,250.60 503.42,246.72 503.92,243.21 504.76,240.07 505.93,237.30 507.43,234.90 509.27,232.87 511.45,231.21 513.96,229.91 516.81,228.99 519.99,228.43 523.50,228.25"/>
    </edge>
    <edge id=":c3_3" function="internal">
        <lane id=":c3_3_0" index="0" disallow="pedestrian custom1" speed="11.23" length="28.89" width="3.50" shape="523.50,231.75 520.59,231.91 517.96,232.37 515.61,233.15 513.53,234.24 511.73,235.64 510.21,237.36 508.96,239.38 508.00,241.72 507.30,244.37 506.89,247.33 506.75,250.60"/>
    </edge>
    <edge id=":c3_4" function="internal">
        <lane id=":c3_4_0" index="0" disallow="pedestrian custom1" speed="13.89" length="37.96" width="3.50" shape="523.50,231.75 521.71,231.72 519.18,231.64 516.03,231.50 512.41,231.33 508.47,231.11 504.32,230.86 500.13,230.58 496.03,230.27 492.15,229.95 488.64,229.61 485.63,229.27"/>
    </edge>
    <edge id=":c3_5" function="internal">
        <lane id=":c3_5_0" index="0" disallow="pedestrian custom1" speed="12.38" length="7.67" width="3.50" shape="523.50,231.75 519.99,231.56 516.81,230.98 515.93,230.69"/>
    </edge>
    <edge id=":c3_12" function="internal">
        <lane id=":c3_12_0" index="0" disallow="pedestrian custom1" speed="12.38" length="27.64" width="3.50" shape="515.93,230.69 513.96,230.02 511.45,228.68 509.27,226.95 507.43,224.83 505.93,222.33 504.76,219.45 503.92,216.19 503.42,212.53 503.25,208.50"/>
    </edge>
    <edge id=":c3_6" function="internal">
        <lane id=":c3_6_0" index="0" disallow="pedestrian custom1" speed="11.37" length="29.64" width="3.50" shape="506.75,208.50 506.89,211.93 507.30,215.03 508.00,217.80 508.96,220.25 510.21,222.37 511.73,224.17 513.53,225.64 515.61,226.78 517.96,227.60 520.59,228.09 523.50,228.25"/>
    </edge>
    <edge id=":c3_7" function="internal">
        <lane id=":c3_7_0" index="0" disallow="pedestrian custom1" speed="13.89" length="42.10" width="3.50" shape="506.75,208.50 506.75,250.60"/>
    </edge>
    <edge id=":c3_8" function="internal">
        <lane id=":c3_8_0" index="0" disallow="pedestrian custom1" speed="11.93" length="35.95" width="3.50" shape="506.75,208.50 506.63,212.74 506.23,216.49 505.54,219.75 504.52,222.54 503.14,224.86 501.38,226.71 499.19,228.11 496.55,229.06 493.43,229.56 489.80,229.63 485.63,229.27"/>
    </edge>
    <edge id=":c3_9" function="internal">
        <lane id=":c3_9_0" index="0" disallow="pedestrian custom1" speed="10.73" length="28.83" width="3.50" shape="486.08,225.79 489.06,226.02 491.76,225.88 494.17,225.39 496.30,224.53 498.14,223.32 499.70,221.75 500.98,219.82 501.97,217.53 502.68,214.88 503.11,211.87 503.25,208.50"/>
    </edge>
    <edge id=":c3_10" function="internal">
        <lane id=":c3_10_0" index="0" disallow="pedestrian custom1" speed="13.89" length="37.51" width="3.50" shape="486.08,225.79 489.07,226.14 492.56,226.48 496.39,226.80 500.44,227.10 504.58,227.37 508.66,227.62 512.55,227.84 516.11,228.01 519.22,228.14 521.73,228.22 523.50,228.25"/>
    </edge>
    <edge id=":c3_11" function="internal">
        <lane id=":c3_11_0" index="0" disallow="pedestrian custom1" speed="13.14" length="6.76" width="3.50" shape="486.08,225.79 489.67,226.44 492.66,227.33"/>
    </edge>
    <edge id=":c3_13" function="internal">
        <lane id=":c3_13_0" index="0" disallow="pedestrian custom1" speed="13.14" length="29.27" width="3.50" shape="492.66,227.33 492.91,227.41 495.82,228.70 498.38,230.31 500.60,232.24 502.48,234.50 504.02,237.07 505.21,239.97 506.07,243.19 506.58,246.73 506.75,250.60"/>
    </edge>
    <edge id=":e_0" function="internal">
        <lane id=":e_0_0" index="0" disallow="pedestrian custom1" speed="10.91" length="27.17" width="3.50" shape="688.25,238.50 688.11,235.59 687.70,232.96 687.00,230.61 686.04,228.53 684.79,226.73 683.27,225.21 681.47,223.96 679.39,223.00 677.04,222.30 674.41,221.89 671.50,221.75"/>
    </edge>
    <edge id=":e_1" function="internal">
        <lane id=":e_1_0" index="0" disallow="pedestrian custom1" speed="13.89" length="37.00" width="3.50" shape="688.25,238.50 688.25,201.50"/>
    </edge>
    <edge id=":e_2" function="internal">
        <lane id=":e_2_0" index="0" disallow="pedestrian custom1" speed="13.89" length="37.00" width="3.50" shape="691.75,201.50 691.75,238.50"/>
    </edge>
    <edge id=":e_3" function="internal">
        <lane id=":e_3_0" index="0" disallow="pedestrian custom1" speed="11.95" length="7.29" width="3.50" shape="691.75,201.50 691.58,205.01 691.08,208.19 690.92,208.73"/>
    </edge>
    <edge id=":e_6" function="internal">
        <lane id=":e_6_0" index="0" disallow="pedestrian custom1" speed="11.95" length="25.55" width="3.50" shape="690.92,208.73 690.24,211.04 689.07,213.55 687.57,215.73 685.73,217.57 683.55,219.07 681.04,220.24 678.19,221.08 675.01,221.58 671.50,221.75"/>
    </edge>
    <edge id=":e_4" function="internal">
        <lane id=":e_4_0" index="0" disallow="pedestrian custom1" speed="10.91" length="27.17" width="3.50" shape="671.50,218.25 674.41,218.11 677.04,217.70 679.39,217.00 681.47,216.04 683.27,214.79 684.79,213.27 686.04,211.47 687.00,209.39 687.70,207.04 688.11,204.41 688.25,201.50"/>
    </edge>
    <edge id=":e_5" function="internal">
        <lane id=":e_5_0" index="0" disallow="pedestrian custom1" speed="11.95" length="32.84" width="3.50" shape="671.50,218.25 675.01,218.42 678.19,218.92 681.04,219.76 683.55,220.93 685.73,222.43 687.57,224.27 689.07,226.45 690.24,228.96 691.08,231.81 691.58,234.99 691.75,238.50"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian custom1" speed="13.89" length="36.21" width="3.50" shape="187.66,453.52 184.68,453.26 181.28,453.01 177.56,452.77 173.66,452.55 169.69,452.35 165.78,452.18 162.06,452.03 158.65,451.91 155.67,451.82 153.24,451.77 151.50,451.75"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" disallow="pedestrian custom1" speed="12.77" length="6.57" width="3.50" shape="187.66,453.52 184.29,453.00 181.24,452.15"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" disallow="pedestrian custom1" speed="12.77" length="28.21" width="3.50" shape="181.24,452.15 178.51,450.95 176.11,449.43 174.02,447.56 172.26,445.36 170.82,442.82 169.69,439.95 168.89,436.74 168.41,433.20 168.25,429.32"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" disallow="pedestrian custom1" speed="11.79" length="29.52" width="3.50" shape="171.75,429.32 171.88,432.65 172.29,435.69 172.96,438.44 173.90,440.90 175.11,443.07 176.59,444.95 178.33,446.55 180.35,447.85 182.63,448.87 185.18,449.60 188.00,450.04"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" disallow="pedestrian custom1" speed="12.26" length="34.63" width="3.50" shape="171.75,429.32 171.58,433.21 171.08,436.73 170.24,439.89 169.07,442.67 167.57,445.08 165.73,447.12 163.55,448.78 161.04,450.08 158.19,451.01 155.01,451.56 151.50,451.75"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" disallow="pedestrian custom1" speed="11.25" length="28.96" width="3.50" shape="151.50,448.25 154.41,448.09 157.04,447.62 159.39,446.84 161.47,445.75 163.27,444.34 164.79,442.62 166.04,440.58 167.00,438.24 167.70,435.58 168.11,432.61 168.25,429.32"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" disallow="pedestrian custom1" speed="13.89" length="36.55" width="3.50" shape="151.50,448.25 153.25,448.27 155.70,448.33 158.71,448.42 162.17,448.54 165.93,448.69 169.89,448.86 173.90,449.06 177.84,449.28 181.59,449.52 185.02,449.77 188.00,450.04"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" disallow="pedestrian custom1" speed="13.89" length="35.77" width="3.50" shape="353.50,446.75 351.77,446.78 349.37,446.86 346.43,446.99 343.07,447.16 339.41,447.38 335.57,447.64 331.66,447.93 327.82,448.26 324.15,448.61 320.79,448.99 317.84,449.39"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" disallow="pedestrian custom1" speed="12.24" length="6.21" width="3.50" shape="353.50,446.75 349.99,446.57 347.33,446.10"/>
    </edge>
    <edge id=":n2_6" function="internal">
        <lane id=":n2_6_0" index="0" disallow="pedestrian custom1" speed="12.24" length="28.30" width="3.50" shape="347.33,446.10 346.81,446.01 343.96,445.09 341.45,443.80 339.27,442.15 337.43,440.12 335.93,437.73 334.76,434.96 333.92,431.83 333.42,428.33 333.25,424.47"/>
    </edge>
    <edge id=":n2_2" function="internal">
        <lane id=":n2_2_0" index="0" disallow="pedestrian custom1" speed="11.22" length="28.83" width="3.50" shape="336.75,424.47 336.89,427.73 337.30,430.68 338.00,433.31 338.96,435.64 340.21,437.66 341.73,439.37 343.53,440.77 345.61,441.85 347.96,442.63 350.59,443.09 353.50,443.25"/>
    </edge>
    <edge id=":n2_3" function="internal">
        <lane id=":n2_3_0" index="0" disallow="pedestrian custom1" speed="13.03" length="34.73" width="3.50" shape="336.75,424.47 336.59,428.31 336.12,431.85 335.34,435.06 334.25,437.96 332.84,440.54 331.12,442.81 329.09,444.76 326.75,446.39 324.09,447.71 321.12,448.71 317.84,449.39"/>
    </edge>
    <edge id=":n2_4" function="internal">
        <lane id=":n2_4_0" index="0" disallow="pedestrian custom1" speed="12.07" length="29.67" width="3.50" shape="317.31,445.93 320.08,445.35 322.58,444.50 324.82,443.37 326.80,441.97 328.51,440.29 329.96,438.34 331.14,436.11 332.06,433.61 332.72,430.84 333.12,427.79 333.25,424.47"/>
    </edge>
    <edge id=":n2_5" function="internal">
        <lane id=":n2_5_0" index="0" disallow="pedestrian custom1" speed="13.89" length="36.30" width="3.50" shape="317.31,445.93 320.27,445.53 323.67,445.15 327.39,444.79 331.29,444.46 335.27,444.16 339.18,443.90 342.91,443.67 346.33,443.49 349.32,443.36 351.75,443.28 353.50,443.25"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" disallow="pedestrian custom1" speed="13.89" length="35.45" width="3.50" shape="531.64,451.25 529.85,450.85 527.22,450.39 523.95,449.87 520.21,449.33 516.19,448.78 512.08,448.26 508.05,447.78 504.30,447.36 501.00,447.04 498.34,446.83 496.50,446.75"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" disallow="pedestrian custom1" speed="13.46" length="5.29" width="3.50" shape="531.64,451.25 528.45,450.23 526.67,449.46"/>
    </edge>
    <edge id=":n3_6" function="internal">
        <lane id=":n3_6_0" index="0" disallow="pedestrian custom1" speed="13.46" length="28.33" width="3.50" shape="526.67,449.46 525.56,448.97 522.98,447.46 520.70,445.71 518.72,443.70 517.05,441.45 515.68,438.96 514.62,436.21 513.86,433.22 513.40,429.98 513.25,426.50"/>
    </edge>
    <edge id=":n3_2" function="internal">
        <lane id=":n3_2_0" index="0" disallow="pedestrian custom1" speed="12.52" length="28.97" width="3.50" shape="516.75,426.50 516.88,429.51 517.27,432.31 517.92,434.89 518.84,437.27 520.01,439.42 521.45,441.36 523.15,443.09 525.10,444.61 527.32,445.91 529.80,447.00 532.54,447.87"/>
    </edge>
    <edge id=":n3_3" function="internal">
        <lane id=":n3_3_0" index="0" disallow="pedestrian custom1" speed="11.95" length="32.84" width="3.50" shape="516.75,426.50 516.58,430.01 516.08,433.19 515.24,436.04 514.07,438.55 512.57,440.73 510.73,442.57 508.55,444.07 506.04,445.24 503.19,446.08 500.01,446.58 496.50,446.75"/>
    </edge>
    <edge id=":n3_4" function="internal">
        <lane id=":n3_4_0" index="0" disallow="pedestrian custom1" speed="10.91" length="27.17" width="3.50" shape="496.50,443.25 499.41,443.11 502.04,442.70 504.39,442.00 506.47,441.04 508.27,439.79 509.79,438.27 511.04,436.47 512.00,434.39 512.70,432.04 513.11,429.41 513.25,426.50"/>
    </edge>
    <edge id=":n3_5" function="internal">
        <lane id=":n3_5_0" index="0" disallow="pedestrian custom1" speed="13.89" length="36.36" width="3.50" shape="496.50,443.25 498.36,443.33 501.07,443.55 504.46,443.88 508.32,444.31 512.47,444.81 516.70,445.35 520.84,445.91 524.68,446.47 528.04,446.99 530.73,447.47 532.54,447.87"/>
    </edge>
    <edge id=":s1_0" function="internal">
        <lane id=":s1_0_0" index="0" disallow="pedestrian custom1" speed="12.10" length="33.67" width="3.50" shape="173.25,20.25 173.06,17.04 172.49,14.13 171.54,11.53 170.22,9.24 168.51,7.25 166.43,5.57 163.96,4.20 161.12,3.13 157.90,2.36 154.30,1.90 150.32,1.75"/>
    </edge>
    <edge id=":s1_1" function="internal">
        <lane id=":s1_1_0" index="0" disallow="pedestrian custom1" speed="13.74" length="34.59" width="3.50" shape="173.25,20.25 173.40,16.46 173.83,12.95 174.56,9.72 175.57,6.75 176.88,4.07 178.48,1.66 180.37,-0.48 182.55,-2.35 185.02,-3.93 187.78,-5.25 190.83,-6.29"/>
    </edge>
    <edge id=":s1_2" function="internal">
        <lane id=":s1_2_0" index="0" disallow="pedestrian custom1" speed="12.82" length="30.00" width="3.50" shape="191.78,-2.92 189.17,-2.03 186.81,-0.89 184.70,0.49 182.84,2.11 181.22,3.97 179.86,6.08 178.74,8.43 177.87,11.02 177.25,13.85 176.87,16.93 176.75,20.25"/>
    </edge>
    <edge id=":s1_3" function="internal">
        <lane id=":s1_3_0" index="0" disallow="pedestrian custom1" speed="13.89" length="41.78" width="3.50" shape="191.78,-2.92 188.76,-2.20 185.06,-1.52 180.86,-0.89 176.33,-0.32 171.65,0.20 167.00,0.65 162.56,1.03 158.49,1.34 154.97,1.56 152.19,1.70 150.32,1.75"/>
    </edge>
    <edge id=":s1_4" function="internal">
        <lane id=":s1_4_0" index="0" disallow="pedestrian custom1" speed="13.89" length="40.82" width="3.50" shape="150.32,-1.75 152.17,-1.79 154.89,-1.93 158.31,-2.14 162.27,-2.43 166.59,-2.79 171.11,-3.23 175.66,-3.72 180.08,-4.28 184.19,-4.90 187.83,-5.57 190.83,-6.29"/>
    </edge>
    <edge id=":s1_5" function="internal">
        <lane id=":s1_5_0" index="0" disallow="pedestrian custom1" speed="13.04" length="7.08" width="3.50" shape="150.32,-1.75 154.90,-1.57 157.37,-1.24"/>
    </edge>
    <edge id=":s1_6" function="internal">
        <lane id=":s1_6_0" index="0" disallow="pedestrian custom1" speed="13.04" length="32.26" width="3.50" shape="157.37,-1.24 159.05,-1.02 162.77,-0.11 166.05,1.16 168.89,2.79 171.29,4.79 173.25,7.16 174.78,9.88 175.88,12.97 176.53,16.43 176.75,20.25"/>
    </edge>
    <edge id=":s2_0" function="internal">
        <lane id=":s2_0_0" index="0" allow="custom1" speed="11.36" length="26.99" width="2.50" shape="340.70,5.38 340.51,2.57 340.05,0.00 339.34,-2.33 338.37,-4.42 337.14,-6.28 335.65,-7.90 333.91,-9.28 331.90,-10.42 329.64,-11.32 327.12,-11.99 324.33,-12.41"/>
        <lane id=":s2_0_1" index="1" disallow="pedestrian custom1" speed="12.29" length="31.41" width="3.50" shape="343.70,5.31 343.47,2.04 342.95,-0.95 342.12,-3.66 340.99,-6.10 339.56,-8.26 337.83,-10.14 335.79,-11.74 333.46,-13.07 330.82,-14.12 327.89,-14.90 324.65,-15.40"/>
    </edge>
    <edge id=":s2_2" function="internal">
        <lane id=":s2_2_0" index="0" disallow="pedestrian custom1" speed="12.43" length="5.30" width="3.50" shape="343.70,5.31 343.80,1.48 344.01,0.03"/>
    </edge>
    <edge id=":s2_8" function="internal">
        <lane id=":s2_8_0" index="0" disallow="pedestrian custom1" speed="12.43" length="30.92" width="3.50" shape="344.01,0.03 344.29,-1.98 345.17,-5.08 346.43,-7.82 348.08,-10.19 350.12,-12.19 352.54,-13.83 355.34,-15.11 358.54,-16.02 362.11,-16.57 366.08,-16.75"/>
    </edge>
    <edge id=":s2_3" function="internal">
        <lane id=":s2_3_0" index="0" disallow="pedestrian custom1" speed="11.43" length="30.45" width="3.50" shape="366.08,-13.25 362.73,-13.10 359.72,-12.64 357.02,-11.88 354.66,-10.81 352.61,-9.43 350.90,-7.75 349.51,-5.76 348.44,-3.47 347.70,-0.88 347.29,2.03 347.20,5.23"/>
    </edge>
    <edge id=":s2_4" function="internal">
        <lane id=":s2_4_0" index="0" disallow="pedestrian custom1" speed="13.89" length="41.49" width="3.50" shape="366.08,-13.25 364.21,-13.28 361.45,-13.35 357.97,-13.47 353.93,-13.63 349.52,-13.82 344.89,-14.04 340.23,-14.29 335.71,-14.55 331.49,-14.82 327.74,-15.11 324.65,-15.40"/>
    </edge>
    <edge id=":s2_5" function="internal">
        <lane id=":s2_5_0" index="0" allow="custom1" speed="13.89" length="41.00" width="2.50" shape="325.33,-21.86 329.56,-21.21 333.39,-20.20 336.83,-18.83 339.88,-17.09 342.53,-15.00 344.79,-12.54 346.66,-9.72 348.13,-6.54 349.22,-3.00 349.90,0.90 350.20,5.17"/>
    </edge>
    <edge id=":s2_6" function="internal">
        <lane id=":s2_6_0" index="0" disallow="pedestrian custom1" speed="13.89" length="41.12" width="3.50" shape="325.02,-18.88 328.10,-18.59 331.82,-18.31 336.01,-18.03 340.49,-17.77 345.10,-17.53 349.67,-17.31 354.04,-17.12 358.03,-16.97 361.48,-16.85 364.22,-16.78 366.08,-16.75"/>
    </edge>
    <edge id=":s2_7" function="internal">
        <lane id=":s2_7_0" index="0" disallow="pedestrian custom1" speed="13.23" length="36.57" width="3.50" shape="325.02,-18.88 328.79,-18.30 332.21,-17.40 335.28,-16.17 337.99,-14.62 340.36,-12.76 342.38,-10.56 344.04,-8.05 345.36,-5.21 346.32,-2.05 346.94,1.43 347.20,5.23"/>
    </edge>
    <edge id=":s3_0" function="internal">
        <lane id=":s3_0_0" index="0" disallow="pedestrian custom1" speed="10.91" length="27.17" width="3.50" shape="523.25,3.50 523.11,0.59 522.70,-2.04 522.00,-4.39 521.04,-6.47 519.79,-8.27 518.27,-9.79 516.47,-11.04 514.39,-12.00 512.04,-12.70 509.41,-13.11 506.50,-13.25"/>
    </edge>
    <edge id=":s3_1" function="internal">
        <lane id=":s3_1_0" index="0" disallow="pedestrian custom1" speed="11.95" length="32.84" width="3.50" shape="523.25,3.50 523.42,-0.01 523.92,-3.19 524.76,-6.04 525.93,-8.55 527.43,-10.73 529.27,-12.57 531.45,-14.07 533.96,-15.24 536.81,-16.08 539.99,-16.58 543.50,-16.75"/>
    </edge>
    <edge id=":s3_2" function="internal">
        <lane id=":s3_2_0" index="0" disallow="pedestrian custom1" speed="10.91" length="27.17" width="3.50" shape="543.50,-13.25 540.59,-13.11 537.96,-12.70 535.61,-12.00 533.53,-11.04 531.73,-9.79 530.21,-8.27 528.96,-6.47 528.00,-4.39 527.30,-2.04 526.89,0.59 526.75,3.50"/>
    </edge>
    <edge id=":s3_3" function="internal">
        <lane id=":s3_3_0" index="0" disallow="pedestrian custom1" speed="13.89" length="37.00" width="3.50" shape="543.50,-13.25 506.50,-13.25"/>
    </edge>
    <edge id=":s3_4" function="internal">
        <lane id=":s3_4_0" index="0" disallow="pedestrian custom1" speed="13.89" length="37.00" width="3.50" shape="506.50,-16.75 543.50,-16.75"/>
    </edge>
    <edge id=":s3_5" function="internal">
        <lane id=":s3_5_0" index="0" disallow="pedestrian custom1" speed="11.95" length="7.29" width="3.50" shape="506.50,-16.75 510.01,-16.58 513.19,-16.08 513.73,-15.92"/>
    </edge>
    <edge id=":s3_6" function="internal">
        <lane id=":s3_6_0" index="0" disallow="pedestrian custom1" speed="11.95" length="25.55" width="3.50" shape="513.73,-15.92 516.04,-15.24 518.55,-14.07 520.73,-12.57 522.57,-10.73 524.07,-8.55 525.24,-6.04 526.08,-3.19 526.58,-0.01 526.75,3.50"/>
    </edge>
    <edge id=":w_0" function="internal">
        <lane id=":w_0_0" index="0" disallow="pedestrian custom1" speed="13.89" length="42.03" width="3.50" shape="-1.75,236.25 -1.75,194.22"/>
    </edge>
    <edge id=":w_1" function="internal">
        <lane id=":w_1_0" index="0" disallow="pedestrian custom1" speed="12.03" length="34.97" width="3.50" shape="-1.75,236.25 -1.58,232.25 -1.06,228.65 -0.21,225.46 0.99,222.67 2.53,220.29 4.42,218.32 6.65,216.75 9.22,215.58 12.13,214.82 15.38,214.46 18.98,214.51"/>
    </edge>
    <edge id=":w_2" function="internal">
        <lane id=":w_2_0" index="0" disallow="pedestrian custom1" speed="10.99" length="29.02" width="3.50" shape="18.75,218.00 15.80,217.97 13.13,218.27 10.74,218.91 8.63,219.89 6.81,221.21 5.26,222.87 4.00,224.87 3.01,227.20 2.31,229.88 1.89,232.89 1.75,236.25"/>
    </edge>
    <edge id=":w_3" function="internal">
        <lane id=":w_3_0" index="0" disallow="pedestrian custom1" speed="12.72" length="35.47" width="3.50" shape="18.75,218.00 15.19,217.58 11.97,216.81 9.09,215.69 6.55,214.23 4.35,212.41 2.49,210.25 0.96,207.74 -0.23,204.88 -1.07,201.68 -1.58,198.12 -1.75,194.22"/>
    </edge>
    <edge id=":w_4" function="internal">
        <lane id=":w_4_0" index="0" disallow="pedestrian custom1" speed="11.74" length="30.06" width="3.50" shape="1.75,194.22 1.89,197.55 2.32,200.59 3.03,203.32 4.03,205.76 5.31,207.90 6.88,209.75 8.73,211.30 10.86,212.55 13.29,213.50 15.99,214.15 18.98,214.51"/>
    </edge>
    <edge id=":w_5" function="internal">
        <lane id=":w_5_0" index="0" disallow="pedestrian custom1" speed="13.89" length="42.03" width="3.50" shape="1.75,194.22 1.75,236.25"/>
    </edge>

    <edge id="c1_c2" from="c1" to="c2" priority="2" type="res_parking">
        <lane id="c1_c2_0" index="0" allow="custom1" speed="13.89" length="160.91" width="2.50" shape="168.55,218.85 329.01,206.81"/>
        <lane id="c1_c2_1" index="1" disallow="pedestrian custom1" speed="13.89" length="160.91" width="3.50" shape="168.78,221.84 329.23,209.80"/>
    </edge>
    <edge id="c1_n1" from="c1" to="n1" priority="1" type="res_street" shape="150.00,225.00 150.00,264.97 150.05,266.89 150.18,268.80 150.41,270.70 150.73,272.59 151.14,274.46 151.64,276.31 152.23,278.14 152.90,279.93 153.66,281.69 154.51,283.41 155.43,285.09 156.43,286.73 157.51,288.31 158.67,289.84 159.90,291.31 175.10,308.69 176.33,310.16 177.49,311.69 178.57,313.27 179.57,314.91 180.49,316.59 181.34,318.31 182.10,320.07 182.77,321.86 183.36,323.69 183.86,325.54 184.27,327.41 184.59,329.30 184.82,331.20 184.95,333.11 185.00,335.03 185.00,364.79 184.96,366.59 184.84,368.38 184.64,370.17 184.35,371.95 183.99,373.71 183.55,375.46 183.03,377.18 182.44,378.88 181.77,380.55 173.23,400.45 172.56,402.12 171.97,403.82 171.45,405.54 171.01,407.29 170.65,409.05 170.36,410.83 170.16,412.62 170.04,414.41 170.00,416.21 170.00,450.00">
        <lane id="c1_n1_0" index="0" disallow="pedestrian custom1" speed="13.89" length="196.70" width="3.50" shape="151.75,245.78 151.75,264.97 151.80,266.81 151.92,268.64 152.14,270.45 152.45,272.26 152.84,274.04 153.32,275.81 153.88,277.56 154.52,279.28 155.25,280.96 156.06,282.60 156.94,284.21 157.90,285.78 158.93,287.29 160.04,288.75 161.23,290.17 176.42,307.54 177.70,309.07 178.91,310.67 180.04,312.32 181.08,314.03 182.04,315.78 182.93,317.58 183.72,319.42 184.42,321.28 185.04,323.19 185.56,325.12 185.99,327.08 186.32,329.05 186.56,331.04 186.70,333.03 186.75,335.01 186.75,364.79 186.71,366.67 186.58,368.54 186.37,370.41 186.07,372.27 185.70,374.10 185.24,375.93 184.69,377.72 184.08,379.49 183.39,381.22 174.84,401.14 174.20,402.73 173.63,404.36 173.14,406.01 172.72,407.68 172.37,409.37 172.09,411.07 171.90,412.78 171.79,414.49 171.75,416.23 171.75,429.32"/>
    </edge>
    <edge id="c1_s1" from="c1" to="s1" priority="1" type="res_street" shape="150.00,225.00 150.00,154.00 150.02,152.03 150.06,150.05 150.15,148.08 150.26,146.11 150.41,144.14 150.58,142.18 150.79,140.21 151.04,138.25 151.31,136.30 151.62,134.35 151.96,132.40 152.33,130.47 152.73,128.53 153.17,126.61 153.63,124.69 154.13,122.78 154.66,120.88 155.22,118.99 155.81,117.10 156.44,115.23 157.09,113.37 157.77,111.51 158.49,109.67 159.23,107.85 165.77,92.15 166.51,90.33 167.23,88.49 167.91,86.63 168.56,84.77 169.19,82.90 169.78,81.01 170.34,79.12 170.87,77.22 171.37,75.31 171.83,73.39 172.27,71.47 172.67,69.53 173.04,67.60 173.38,65.65 173.69,63.70 173.96,61.75 174.21,59.79 174.42,57.82 174.59,55.86 174.74,53.89 174.85,51.92 174.94,49.95 174.98,47.97 175.00,46.00 175.00,0.00">
        <lane id="c1_s1_0" index="0" disallow="pedestrian custom1" speed="13.89" length="187.22" width="3.50" shape="148.25,203.72 148.25,154.00 148.27,152.00 148.31,149.99 148.40,147.99 148.51,145.99 148.67,144.00 148.84,142.01 149.05,140.01 149.31,138.02 149.58,136.04 149.89,134.06 150.24,132.08 150.61,130.13 151.02,128.16 151.47,126.21 151.93,124.26 152.44,122.32 152.98,120.40 153.55,118.48 154.15,116.56 154.78,114.66 155.44,112.78 156.13,110.89 156.86,109.02 157.61,107.18 164.15,91.48 164.88,89.68 165.59,87.87 166.26,86.04 166.90,84.20 167.53,82.36 168.11,80.50 168.66,78.64 169.18,76.76 169.67,74.88 170.13,72.99 170.56,71.10 170.95,69.19 171.32,67.28 171.65,65.36 171.96,63.44 172.23,61.52 172.47,59.59 172.68,57.65 172.85,55.72 172.99,53.77 173.10,51.83 173.19,49.89 173.23,47.94 173.25,45.99 173.25,20.25"/>
    </edge>
    <edge id="c1_w" from="c1" to="w" priority="2" type="res_parking">
        <lane id="c1_w_0" index="0" allow="custom1" speed="13.89" length="112.52" width="2.50" shape="130.82,228.48 18.55,221.00"/>
        <lane id="c1_w_1" index="1" disallow="pedestrian custom1" speed="13.89" length="112.52" width="3.50" shape="131.02,225.49 18.75,218.00"/>
    </edge>
    <edge id="c2_c1" from="c2" to="c1" priority="2" type="res_parking">
        <lane id="c2_c1_0" index="0" allow="custom1" speed="13.89" length="160.91" width="2.50" shape="329.72,216.28 169.26,228.32"/>
        <lane id="c2_c1_1" index="1" disallow="pedestrian custom1" speed="13.89" length="160.91" width="3.50" shape="329.50,213.29 169.04,225.33"/>
    </edge>
    <edge id="c2_c3" from="c2" to="c3" priority="2" type="res_parking">
        <lane id="c2_c3_0" index="0" allow="custom1" speed="13.89" length="116.82" width="2.50" shape="370.60,207.87 486.46,222.82"/>
        <lane id="c2_c3_1" index="1" disallow="pedestrian custom1" speed="13.89" length="116.82" width="3.50" shape="370.22,210.84 486.08,225.79"/>
    </edge>
    <edge id="c2_n2" from="c2" to="n2" priority="1" type="res_street" shape="350.00,210.00 350.00,271.53 349.99,273.47 349.95,275.40 349.89,277.33 349.80,279.27 349.69,281.20 349.55,283.13 349.39,285.05 349.20,286.98 348.99,288.90 348.75,290.82 348.49,292.74 348.21,294.65 347.90,296.56 347.56,298.46 347.20,300.36 346.82,302.26 346.41,304.15 345.98,306.04 345.52,307.91 339.48,332.09 339.02,333.96 338.59,335.85 338.18,337.74 337.80,339.64 337.44,341.54 337.10,343.44 336.79,345.35 336.51,347.26 336.25,349.18 336.01,351.10 335.80,353.02 335.61,354.95 335.45,356.87 335.31,358.80 335.20,360.73 335.11,362.67 335.05,364.60 335.01,366.53 335.00,368.47 335.00,445.00">
        <lane id="c2_n2_0" index="0" disallow="pedestrian custom1" speed="13.89" length="194.44" width="3.50" shape="351.75,231.50 351.75,271.53 351.74,273.49 351.70,275.45 351.64,277.40 351.55,279.36 351.44,281.31 351.29,283.27 351.13,285.21 350.94,287.16 350.73,289.10 350.49,291.05 350.22,292.98 349.94,294.92 349.63,296.85 349.28,298.78 348.92,300.69 348.53,302.62 348.12,304.53 347.68,306.44 347.22,308.33 341.18,332.51 340.72,334.36 340.30,336.23 339.89,338.10 339.52,339.97 339.16,341.86 338.83,343.73 338.52,345.62 338.24,347.50 337.99,349.41 337.75,351.30 337.54,353.20 337.35,355.11 337.19,357.01 337.06,358.91 336.95,360.82 336.86,362.74 336.80,364.65 336.76,366.55 336.75,368.47 336.75,424.47"/>
    </edge>
    <edge id="c2_s2" from="c2" to="s2" priority="2" type="res_parking">
        <lane id="c2_s2_0" index="0" allow="custom1" speed="13.89" length="184.08" width="2.50" shape="344.79,189.42 340.70,5.38"/>
        <lane id="c2_s2_1" index="1" disallow="pedestrian custom1" speed="13.89" length="184.08" width="3.50" shape="347.79,189.35 343.70,5.31"/>
    </edge>
    <edge id="c3_c2" from="c3" to="c2" priority="2" type="res_parking">
        <lane id="c3_c2_0" index="0" allow="custom1" speed="13.89" length="116.82" width="2.50" shape="485.25,232.24 369.38,217.29"/>
        <lane id="c3_c2_1" index="1" disallow="pedestrian custom1" speed="13.89" length="116.82" width="3.50" shape="485.63,229.27 369.77,214.32"/>
    </edge>
    <edge id="c3_e" from="c3" to="e" priority="1" type="res_street" shape="505.00,230.00 538.43,230.00 540.39,229.95 542.35,229.81 544.30,229.57 546.24,229.23 548.15,228.80 550.04,228.28 551.91,227.66 553.74,226.96 555.53,226.16 557.29,225.28 559.00,224.31 560.65,223.26 562.26,222.13 563.81,220.92 565.29,219.64 566.72,218.28 573.28,211.72 574.71,210.36 576.19,209.08 577.74,207.87 579.35,206.74 581.00,205.69 582.71,204.72 584.47,203.84 586.26,203.04 588.09,202.34 589.96,201.72 591.85,201.20 593.76,200.77 595.70,200.43 597.65,200.19 599.61,200.05 601.57,200.00 602.89,200.00 604.85,200.05 606.80,200.19 608.75,200.43 610.68,200.77 612.59,201.19 614.48,201.72 616.34,202.33 618.17,203.03 619.96,203.83 621.71,204.71 623.42,205.67 625.08,206.72 634.92,213.28 636.58,214.33 638.29,215.29 640.04,216.17 641.83,216.97 643.66,217.67 645.52,218.28 647.41,218.81 649.32,219.23 651.25,219.57 653.20,219.81 655.15,219.95 657.11,220.00 690.00,220.00">
        <lane id="c3_e_0" index="0" disallow="pedestrian custom1" speed="13.89" length="161.63" width="3.50" shape="523.50,228.25 538.43,228.25 540.31,228.20 542.18,228.07 544.04,227.84 545.90,227.51 547.73,227.10 549.53,226.60 551.32,226.01 553.07,225.34 554.78,224.58 556.47,223.74 558.10,222.81 559.68,221.81 561.22,220.72 562.70,219.57 564.11,218.34 565.50,217.03 572.05,210.48 573.53,209.06 575.08,207.73 576.70,206.46 578.38,205.29 580.10,204.19 581.89,203.18 583.72,202.26 585.59,201.42 587.50,200.69 589.45,200.04 591.43,199.50 593.42,199.05 595.44,198.70 597.48,198.45 599.53,198.30 601.54,198.25 602.92,198.25 604.93,198.30 606.97,198.45 609.01,198.70 611.02,199.05 613.01,199.49 614.99,200.05 616.93,200.68 618.84,201.41 620.71,202.25 622.53,203.16 624.32,204.17 626.03,205.25 635.89,211.82 637.48,212.83 639.11,213.74 640.79,214.59 642.50,215.35 644.25,216.02 646.03,216.61 647.83,217.11 649.66,217.51 651.51,217.84 653.37,218.07 655.23,218.20 657.13,218.25 671.50,218.25"/>
    </edge>
    <edge id="c3_n3" from="c3" to="n3" priority="1" type="res_street" shape="505.00,230.00 505.00,262.03 504.97,263.97 504.87,265.91 504.72,267.84 504.50,269.77 504.22,271.69 503.87,273.60 503.47,275.50 503.00,277.38 502.48,279.24 501.89,281.09 501.25,282.92 500.54,284.73 499.78,286.51 498.96,288.27 498.08,290.00 497.15,291.70 496.16,293.37 495.13,295.01 489.87,302.99 488.84,304.63 487.85,306.30 486.92,308.00 486.04,309.73 485.22,311.49 484.46,313.27 483.75,315.08 483.11,316.91 482.52,318.76 482.00,320.62 481.53,322.50 481.13,324.40 480.78,326.31 480.50,328.23 480.28,330.16 480.13,332.09 480.03,334.03 480.00,335.97 480.00,336.29 480.04,338.25 480.15,340.21 480.35,342.17 480.62,344.11 480.96,346.04 481.38,347.96 481.88,349.86 482.45,351.74 483.09,353.60 483.81,355.42 484.59,357.22 485.45,358.99 486.38,360.72 487.37,362.41 488.43,364.07 489.55,365.68 490.73,367.24 491.98,368.76 493.28,370.23 494.64,371.64 500.36,377.36 501.72,378.77 503.02,380.24 504.27,381.76 505.45,383.32 506.57,384.93 507.63,386.59 508.62,388.28 509.55,390.01 510.41,391.78 511.19,393.58 511.91,395.40 512.55,397.26 513.12,399.14 513.62,401.04 514.04,402.96 514.38,404.89 514.65,406.83 514.85,408.79 514.96,410.75 515.00,412.71 515.00,445.00">
        <lane id="c3_n3_0" index="0" disallow="pedestrian custom1" speed="13.89" length="191.53" width="3.50" shape="506.75,250.60 506.75,262.03 506.72,264.03 506.62,266.02 506.46,268.01 506.24,270.00 505.95,271.97 505.59,273.94 505.18,275.89 504.69,277.83 504.16,279.74 503.55,281.64 502.89,283.53 502.16,285.39 501.38,287.22 500.53,289.04 499.63,290.82 498.67,292.57 497.65,294.28 496.60,295.96 491.33,303.95 490.33,305.54 489.37,307.17 488.47,308.82 487.61,310.50 486.82,312.20 486.08,313.93 485.39,315.69 484.77,317.46 484.20,319.26 483.69,321.07 483.24,322.89 482.85,324.74 482.51,326.59 482.24,328.46 482.02,330.33 481.88,332.20 481.78,334.09 481.75,335.99 481.75,336.26 481.79,338.18 481.89,340.07 482.09,341.96 482.35,343.84 482.68,345.70 483.08,347.55 483.56,349.38 484.12,351.20 484.73,352.99 485.43,354.75 486.18,356.49 487.01,358.19 487.91,359.86 488.86,361.50 489.89,363.10 490.97,364.65 492.10,366.16 493.31,367.62 494.57,369.04 495.89,370.41 501.60,376.13 503.01,377.58 504.35,379.10 505.64,380.68 506.87,382.29 508.03,383.96 509.12,385.68 510.15,387.42 511.11,389.21 512.00,391.05 512.81,392.91 513.55,394.79 514.22,396.72 514.80,398.66 515.32,400.63 515.76,402.62 516.11,404.62 516.39,406.62 516.59,408.65 516.71,410.68 516.75,412.69 516.75,426.50"/>
    </edge>
    <edge id="c3_s3" from="c3" to="s3" priority="1" type="res_street" shape="505.00,230.00 505.00,196.99 505.06,195.06 505.25,193.13 505.56,191.23 505.99,189.34 506.54,187.49 507.21,185.68 508.00,183.92 508.89,182.20 509.90,180.56 511.01,178.97 512.22,177.47 513.52,176.04 514.91,174.70 516.39,173.46 517.94,172.31 519.57,171.26 525.87,167.48 527.56,166.42 529.22,165.31 530.84,164.15 532.42,162.93 533.96,161.66 535.45,160.34 536.90,158.97 538.30,157.56 539.66,156.10 540.97,154.59 542.22,153.04 543.43,151.45 544.58,149.82 545.67,148.16 546.71,146.45 547.70,144.72 548.62,142.95 549.49,141.15 550.29,139.33 551.03,137.48 551.72,135.61 552.34,133.71 552.89,131.80 553.38,129.86 553.81,127.92 554.17,125.95 554.47,123.98 554.70,122.00 554.87,120.01 554.97,118.02 555.00,116.03 555.00,113.17 554.97,111.21 554.87,109.25 554.71,107.30 554.49,105.35 554.20,103.41 553.85,101.48 553.44,99.57 552.96,97.66 552.43,95.78 551.83,93.91 551.17,92.07 550.45,90.24 549.67,88.45 548.83,86.67 547.94,84.93 546.99,83.21 545.98,81.53 544.92,79.88 530.04,57.56 529.01,55.89 528.08,54.16 527.28,52.38 526.59,50.54 526.02,48.67 525.57,46.76 525.26,44.83 525.06,42.88 525.00,40.92 525.00,-15.00">
        <lane id="c3_s3_0" index="0" disallow="pedestrian custom1" speed="13.89" length="231.62" width="3.50" shape="503.25,208.50 503.25,196.99 503.31,194.95 503.51,192.90 503.84,190.89 504.30,188.90 504.88,186.94 505.59,185.02 506.42,183.16 507.37,181.34 508.44,179.60 509.61,177.92 510.89,176.33 512.26,174.82 513.74,173.40 515.31,172.09 516.94,170.87 518.65,169.77 524.96,165.98 526.61,164.95 528.22,163.87 529.80,162.75 531.33,161.56 532.82,160.33 534.27,159.05 535.68,157.72 537.04,156.35 538.36,154.93 539.63,153.47 540.84,151.96 542.02,150.42 543.13,148.84 544.19,147.23 545.20,145.56 546.16,143.88 547.06,142.17 547.90,140.42 548.68,138.65 549.40,136.85 550.07,135.04 550.67,133.20 551.20,131.34 551.68,129.46 552.09,127.57 552.44,125.66 552.74,123.75 552.96,121.82 553.12,119.89 553.22,117.96 553.25,116.02 553.25,113.18 553.22,111.27 553.12,109.37 552.97,107.47 552.75,105.58 552.47,103.70 552.13,101.82 551.74,99.97 551.27,98.11 550.75,96.28 550.17,94.47 549.53,92.69 548.83,90.91 548.08,89.17 547.26,87.44 546.39,85.75 545.47,84.08 544.49,82.45 543.46,80.84 528.58,58.53 527.49,56.76 526.51,54.93 525.66,53.05 524.93,51.10 524.33,49.13 523.85,47.10 523.52,45.06 523.31,43.00 523.25,40.95 523.25,3.50"/>
    </edge>
    <edge id="e_c3" from="e" to="c3" priority="1" type="res_street" shape="690.00,220.00 657.11,220.00 655.15,219.95 653.20,219.81 651.25,219.57 649.32,219.23 647.41,218.81 645.52,218.28 643.66,217.67 641.83,216.97 640.04,216.17 638.29,215.29 636.58,214.33 634.92,213.28 625.08,206.72 623.42,205.67 621.71,204.71 619.96,203.83 618.17,203.03 616.34,202.33 614.48,201.72 612.59,201.19 610.68,200.77 608.75,200.43 606.80,200.19 604.85,200.05 602.89,200.00 601.57,200.00 599.61,200.05 597.65,200.19 595.70,200.43 593.76,200.77 591.85,201.20 589.96,201.72 588.09,202.34 586.26,203.04 584.47,203.84 582.71,204.72 581.00,205.69 579.35,206.74 577.74,207.87 576.19,209.08 574.71,210.36 573.28,211.72 566.72,218.28 565.29,219.64 563.81,220.92 562.26,222.13 560.65,223.26 559.00,224.31 557.29,225.28 555.53,226.16 553.74,226.96 551.91,227.66 550.04,228.28 548.15,228.80 546.24,229.23 544.30,229.57 542.35,229.81 540.39,229.95 538.43,230.00 505.00,230.00">
        <lane id="e_c3_0" index="0" disallow="pedestrian custom1" speed="13.89" length="161.63" width="3.50" shape="671.50,221.75 657.11,221.75 655.07,221.70 653.03,221.55 650.99,221.30 648.98,220.95 646.99,220.51 645.01,219.95 643.07,219.32 641.16,218.59 639.29,217.75 637.47,216.84 635.68,215.83 633.97,214.75 624.11,208.18 622.52,207.17 620.89,206.26 619.21,205.41 617.50,204.65 615.75,203.98 613.97,203.39 612.17,202.89 610.34,202.49 608.49,202.16 606.63,201.93 604.77,201.80 602.86,201.75 601.60,201.75 599.69,201.80 597.82,201.93 595.96,202.16 594.10,202.49 592.27,202.90 590.47,203.40 588.68,203.99 586.93,204.66 585.22,205.42 583.53,206.26 581.90,207.19 580.32,208.19 578.78,209.28 577.30,210.43 575.89,211.66 574.50,212.97 567.95,219.52 566.47,220.94 564.92,222.27 563.30,223.54 561.62,224.71 559.90,225.81 558.11,226.82 556.28,227.74 554.41,228.58 552.50,229.31 550.55,229.96 548.57,230.50 546.58,230.95 544.56,231.30 542.52,231.55 540.47,231.70 538.45,231.75 523.50,231.75"/>
    </edge>
    <edge id="e_n3" from="e" to="n3" priority="1" type="res_street" shape="690.00,220.00 690.00,443.00 689.92,444.92 689.67,446.82 689.25,448.69 688.67,450.52 687.94,452.30 687.05,454.00 686.02,455.62 684.85,457.14 683.56,458.56 682.14,459.85 680.62,461.02 679.00,462.05 677.30,462.94 675.52,463.67 673.69,464.25 671.82,464.67 669.92,464.92 668.00,465.00 609.66,465.00 607.70,464.99 605.75,464.95 603.79,464.89 601.84,464.80 599.89,464.68 597.94,464.54 595.99,464.38 594.05,464.19 592.11,463.97 590.17,463.73 588.23,463.46 586.30,463.17 584.37,462.85 582.44,462.51 580.53,462.14 578.61,461.75 576.70,461.33 574.80,460.89 572.90,460.43 571.01,459.94 515.00,445.00">
        <lane id="e_n3_0" index="0" disallow="pedestrian custom1" speed="13.89" length="379.96" width="3.50" shape="691.75,238.50 691.75,443.00 691.67,445.07 691.39,447.13 690.94,449.15 690.32,451.12 689.53,453.04 688.57,454.88 687.45,456.63 686.19,458.26 684.80,459.80 683.26,461.19 681.63,462.45 679.88,463.57 678.04,464.53 676.12,465.32 674.15,465.94 672.13,466.39 670.07,466.67 668.04,466.75 609.66,466.75 607.68,466.74 605.71,466.70 603.72,466.64 601.75,466.55 599.77,466.43 597.81,466.28 595.83,466.12 593.87,465.93 591.90,465.71 589.94,465.47 587.98,465.19 586.03,464.90 584.08,464.57 582.12,464.23 580.19,463.86 578.25,463.46 576.31,463.04 574.40,462.59 572.47,462.13 570.56,461.63 531.64,451.25"/>
    </edge>
    <edge id="e_s3" from="e" to="s3" priority="1" type="res_street" shape="690.00,220.00 690.00,49.11 689.95,47.17 689.78,45.23 689.52,43.31 689.14,41.40 688.66,39.52 688.08,37.66 687.39,35.84 686.60,34.07 685.72,32.34 684.74,30.66 683.67,29.04 682.51,27.48 681.27,25.98 679.95,24.56 678.55,23.21 677.07,21.95 675.53,20.76 673.93,19.67 644.71,0.88 643.04,-0.17 641.35,-1.18 639.64,-2.17 637.92,-3.11 636.17,-4.03 634.41,-4.91 632.63,-5.75 630.83,-6.56 629.02,-7.34 627.19,-8.08 625.35,-8.78 623.50,-9.44 621.63,-10.07 619.75,-10.67 617.86,-11.22 615.96,-11.74 614.05,-12.22 612.13,-12.66 610.20,-13.07 608.27,-13.43 606.33,-13.76 604.38,-14.05 602.42,-14.30 600.46,-14.52 598.50,-14.69 596.54,-14.83 594.57,-14.92 592.60,-14.98 590.63,-15.00 525.00,-15.00">
        <lane id="e_s3_0" index="0" disallow="pedestrian custom1" speed="13.89" length="323.62" width="3.50" shape="688.25,201.50 688.25,49.11 688.20,47.27 688.04,45.42 687.79,43.60 687.43,41.79 686.98,40.00 686.43,38.23 685.77,36.51 685.02,34.82 684.18,33.18 683.25,31.58 682.24,30.05 681.13,28.56 679.95,27.13 678.70,25.79 677.37,24.51 675.97,23.31 674.50,22.18 672.96,21.13 643.76,2.35 642.13,1.32 640.46,0.33 638.78,-0.64 637.09,-1.57 635.37,-2.47 633.65,-3.34 631.90,-4.16 630.12,-4.96 628.35,-5.73 626.55,-6.45 624.74,-7.14 622.93,-7.79 621.08,-8.41 619.24,-9.00 617.38,-9.54 615.52,-10.05 613.64,-10.52 611.75,-10.95 609.86,-11.35 607.96,-11.71 606.05,-12.03 604.14,-12.32 602.21,-12.56 600.29,-12.78 598.36,-12.95 596.44,-13.08 594.50,-13.17 592.56,-13.23 590.62,-13.25 543.50,-13.25"/>
    </edge>
    <edge id="n1_c1" from="n1" to="c1" priority="1" type="res_street" shape="170.00,450.00 170.00,416.21 170.04,414.41 170.16,412.62 170.36,410.83 170.65,409.05 171.01,407.29 171.45,405.54 171.97,403.82 172.56,402.12 173.23,400.45 181.77,380.55 182.44,378.88 183.03,377.18 183.55,375.46 183.99,373.71 184.35,371.95 184.64,370.17 184.84,368.38 184.96,366.59 185.00,364.79 185.00,335.03 184.95,333.11 184.82,331.20 184.59,329.30 184.27,327.41 183.86,325.54 183.36,323.69 182.77,321.86 182.10,320.07 181.34,318.31 180.49,316.59 179.57,314.91 178.57,313.27 177.49,311.69 176.33,310.16 175.10,308.69 159.90,291.31 158.67,289.84 157.51,288.31 156.43,286.73 155.43,285.09 154.51,283.41 153.66,281.69 152.90,279.93 152.23,278.14 151.64,276.31 151.14,274.46 150.73,272.59 150.41,270.70 150.18,268.80 150.05,266.89 150.00,264.97 150.00,225.00">
        <lane id="n1_c1_0" index="0" disallow="pedestrian custom1" speed="13.89" length="196.70" width="3.50" shape="168.25,429.32 168.25,416.21 168.29,414.33 168.42,412.46 168.63,410.59 168.93,408.73 169.30,406.90 169.76,405.07 170.31,403.28 170.92,401.51 171.61,399.78 180.16,379.86 180.80,378.27 181.37,376.64 181.86,374.99 182.28,373.32 182.63,371.63 182.91,369.93 183.10,368.22 183.21,366.51 183.25,364.77 183.25,335.03 183.20,333.19 183.08,331.36 182.86,329.55 182.55,327.74 182.16,325.96 181.68,324.19 181.12,322.44 180.48,320.72 179.75,319.04 178.94,317.40 178.06,315.79 177.10,314.22 176.07,312.71 174.96,311.25 173.77,309.83 158.58,292.46 157.30,290.93 156.09,289.33 154.96,287.68 153.92,285.97 152.96,284.22 152.07,282.42 151.28,280.58 150.58,278.72 149.96,276.81 149.44,274.88 149.01,272.92 148.68,270.95 148.44,268.96 148.30,266.97 148.25,264.99 148.25,245.78"/>
    </edge>
    <edge id="n1_n2" from="n1" to="n2" priority="2" type="res_parking" shape="170.00,450.00 231.14,456.11 233.11,456.30 235.09,456.46 237.07,456.59 239.05,456.69 241.04,456.77 243.02,456.83 245.01,456.85 246.99,456.86 248.98,456.83 250.96,456.78 252.94,456.70 254.93,456.60 256.91,456.47 258.89,456.31 260.86,456.13 262.84,455.92 264.81,455.68 266.78,455.42 268.74,455.13 335.00,445.00">
        <lane id="n1_n2_0" index="0" allow="custom1" speed="13.89" length="129.83" width="2.50" shape="188.30,447.06 231.61,451.38 233.53,451.57 235.44,451.72 237.35,451.85 239.27,451.94 241.21,452.02 243.12,452.08 245.05,452.10 246.97,452.11 248.88,452.08 250.80,452.03 252.72,451.95 254.66,451.86 256.56,451.73 258.48,451.58 260.39,451.40 262.30,451.20 264.21,450.97 266.12,450.72 268.03,450.43 316.86,442.97"/>
        <lane id="n1_n2_1" index="1" disallow="pedestrian custom1" speed="13.89" length="129.83" width="3.50" shape="188.00,450.04 231.31,454.37 233.26,454.56 235.22,454.71 237.17,454.84 239.13,454.94 241.10,455.02 243.06,455.08 245.02,455.10 246.98,455.11 248.94,455.08 250.90,455.03 252.86,454.95 254.83,454.85 256.78,454.72 258.74,454.57 260.69,454.39 262.64,454.18 264.59,453.94 266.54,453.69 268.48,453.40 317.31,445.93"/>
    </edge>
    <edge id="n1_w" from="n1" to="w" priority="1" type="res_street" shape="170.00,450.00 0.00,450.00 -1.96,449.92 -3.91,449.69 -5.84,449.31 -7.73,448.78 -9.57,448.10 -11.35,447.28 -13.06,446.32 -14.69,445.23 -16.24,444.01 -17.68,442.68 -19.01,441.24 -20.23,439.69 -21.32,438.06 -22.28,436.35 -23.10,434.57 -23.78,432.73 -24.31,430.84 -24.69,428.91 -24.92,426.96 -25.00,425.00 -25.00,382.89 -24.99,380.92 -24.95,378.94 -24.88,376.97 -24.79,374.99 -24.67,373.02 -24.53,371.05 -24.36,369.08 -24.17,367.12 -23.95,365.16 -23.70,363.20 -23.43,361.24 -23.13,359.29 -22.81,357.34 -22.46,355.39 -22.08,353.45 -21.68,351.52 -21.26,349.59 -20.81,347.67 -20.33,345.75 -19.83,343.84 -19.30,341.94 -18.75,340.04 -18.17,338.15 -6.83,301.85 -6.25,299.96 -5.70,298.06 -5.17,296.16 -4.67,294.25 -4.19,292.33 -3.74,290.41 -3.32,288.48 -2.92,286.55 -2.54,284.61 -2.19,282.66 -1.87,280.71 -1.57,278.76 -1.30,276.80 -1.05,274.84 -0.83,272.88 -0.64,270.92 -0.47,268.95 -0.33,266.98 -0.21,265.01 -0.12,263.03 -0.05,261.06 -0.01,259.08 0.00,257.11 0.00,215.00">
        <lane id="n1_w_0" index="0" disallow="pedestrian custom1" speed="13.89" length="385.38" width="3.50" shape="151.50,451.75 -0.00,451.75 -2.10,451.67 -4.18,451.42 -6.25,451.01 -8.27,450.45 -10.24,449.72 -12.15,448.84 -13.98,447.81 -15.72,446.65 -17.38,445.34 -18.92,443.92 -20.34,442.38 -21.65,440.72 -22.81,438.98 -23.84,437.15 -24.72,435.24 -25.45,433.27 -26.01,431.25 -26.42,429.18 -26.67,427.10 -26.75,425.04 -26.75,382.89 -26.74,380.90 -26.70,378.89 -26.63,376.90 -26.54,374.90 -26.42,372.90 -26.27,370.91 -26.10,368.92 -25.91,366.94 -25.69,364.95 -25.43,362.97 -25.16,360.99 -24.86,359.02 -24.53,357.04 -24.18,355.07 -23.80,353.10 -23.39,351.16 -22.97,349.20 -22.51,347.26 -22.03,345.32 -21.52,343.38 -20.98,341.46 -20.43,339.54 -19.84,337.63 -8.50,301.33 -7.93,299.46 -7.38,297.58 -6.86,295.70 -6.37,293.82 -5.89,291.92 -5.45,290.02 -5.03,288.12 -4.64,286.20 -4.26,284.29 -3.91,282.36 -3.60,280.44 -3.30,278.51 -3.03,276.57 -2.79,274.63 -2.57,272.70 -2.38,270.76 -2.21,268.81 -2.08,266.86 -1.96,264.92 -1.87,262.96 -1.80,261.01 -1.76,259.06 -1.75,257.11 -1.75,236.25"/>
    </edge>
    <edge id="n2_c2" from="n2" to="c2" priority="1" type="res_street" shape="335.00,445.00 335.00,368.47 335.01,366.53 335.05,364.60 335.11,362.67 335.20,360.73 335.31,358.80 335.45,356.87 335.61,354.95 335.80,353.02 336.01,351.10 336.25,349.18 336.51,347.26 336.79,345.35 337.10,343.44 337.44,341.54 337.80,339.64 338.18,337.74 338.59,335.85 339.02,333.96 339.48,332.09 345.52,307.91 345.98,306.04 346.41,304.15 346.82,302.26 347.20,300.36 347.56,298.46 347.90,296.56 348.21,294.65 348.49,292.74 348.75,290.82 348.99,288.90 349.20,286.98 349.39,285.05 349.55,283.13 349.69,281.20 349.80,279.27 349.89,277.33 349.95,275.40 349.99,273.47 350.00,271.53 350.00,210.00">
        <lane id="n2_c2_0" index="0" disallow="pedestrian custom1" speed="13.89" length="194.44" width="3.50" shape="333.25,424.47 333.25,368.47 333.26,366.51 333.30,364.55 333.36,362.60 333.45,360.64 333.56,358.69 333.71,356.73 333.87,354.79 334.06,352.84 334.27,350.90 334.51,348.95 334.78,347.02 335.06,345.08 335.37,343.15 335.72,341.22 336.08,339.31 336.47,337.38 336.88,335.47 337.32,333.56 337.78,331.67 343.82,307.49 344.28,305.64 344.70,303.77 345.11,301.90 345.48,300.03 345.84,298.14 346.17,296.27 346.48,294.38 346.76,292.50 347.01,290.59 347.25,288.70 347.46,286.80 347.65,284.89 347.81,282.99 347.94,281.09 348.05,279.18 348.14,277.26 348.20,275.35 348.24,273.45 348.25,271.53 348.25,231.50"/>
    </edge>
    <edge id="n2_n1" from="n2" to="n1" priority="2" type="res_parking" shape="335.00,445.00 268.74,455.13 266.78,455.42 264.81,455.68 262.84,455.92 260.86,456.13 258.89,456.31 256.91,456.47 254.93,456.60 252.94,456.70 250.96,456.78 248.98,456.83 246.99,456.86 245.01,456.85 243.02,456.83 241.04,456.77 239.05,456.69 237.07,456.59 235.09,456.46 233.11,456.30 231.14,456.11 170.00,450.00">
        <lane id="n2_n1_0" index="0" allow="custom1" speed="13.89" length="131.46" width="2.50" shape="318.30,452.36 269.46,459.83 267.44,460.12 265.41,460.39 263.38,460.64 261.33,460.86 259.30,461.04 257.26,461.21 255.20,461.34 253.16,461.45 251.12,461.53 249.08,461.58 247.01,461.61 244.97,461.60 242.92,461.58 240.87,461.52 238.83,461.44 236.79,461.33 234.74,461.20 232.69,461.03 230.68,460.84 187.36,456.51"/>
        <lane id="n2_n1_1" index="1" disallow="pedestrian custom1" speed="13.89" length="131.46" width="3.50" shape="317.84,449.39 269.00,456.86 267.02,457.15 265.03,457.42 263.04,457.66 261.03,457.87 259.04,458.05 257.04,458.22 255.03,458.35 253.02,458.45 251.02,458.53 249.02,458.58 247.00,458.61 245.00,458.60 242.98,458.58 240.98,458.52 238.97,458.44 236.97,458.34 234.96,458.21 232.96,458.04 230.97,457.85 187.66,453.52"/>
    </edge>
    <edge id="n2_n3" from="n2" to="n3" priority="1" type="res_street" shape="335.00,445.00 367.18,445.00 369.16,445.06 371.13,445.22 373.09,445.50 375.04,445.89 376.95,446.39 378.84,447.00 380.69,447.71 382.49,448.53 384.25,449.45 385.95,450.46 387.59,451.57 389.17,452.77 390.67,454.06 392.10,455.43 393.45,456.88 394.55,458.12 395.90,459.57 397.33,460.94 398.83,462.23 400.41,463.43 402.05,464.54 403.75,465.55 405.51,466.47 407.31,467.29 409.16,468.00 411.05,468.61 412.96,469.11 414.91,469.50 416.87,469.78 418.84,469.94 420.82,470.00 427.18,470.00 429.16,469.94 431.13,469.78 433.09,469.50 435.04,469.11 436.95,468.61 438.84,468.00 440.69,467.29 442.49,466.47 444.25,465.55 445.95,464.54 447.59,463.43 449.17,462.23 450.67,460.94 452.10,459.57 453.45,458.12 454.55,456.88 455.90,455.43 457.33,454.06 458.83,452.77 460.41,451.57 462.05,450.46 463.75,449.45 465.51,448.53 467.31,447.71 469.16,447.00 471.05,446.39 472.96,445.89 474.91,445.50 476.87,445.22 478.84,445.06 480.82,445.00 515.00,445.00">
        <lane id="n2_n3_0" index="0" disallow="pedestrian custom1" speed="13.89" length="157.89" width="3.50" shape="353.50,443.25 367.18,443.25 369.26,443.31 371.32,443.48 373.39,443.77 375.43,444.18 377.44,444.71 379.42,445.35 381.37,446.10 383.26,446.96 385.10,447.92 386.89,448.98 388.61,450.15 390.27,451.41 391.85,452.76 393.35,454.20 394.74,455.70 395.84,456.94 397.15,458.34 398.51,459.64 399.93,460.87 401.43,462.01 402.99,463.06 404.60,464.02 406.28,464.90 407.99,465.68 409.74,466.35 411.54,466.93 413.35,467.40 415.21,467.77 417.06,468.04 418.94,468.19 420.85,468.25 427.17,468.25 429.06,468.19 430.94,468.04 432.79,467.77 434.65,467.40 436.46,466.93 438.26,466.35 440.01,465.68 441.72,464.90 443.40,464.02 445.01,463.06 446.57,462.01 448.07,460.87 449.49,459.64 450.85,458.34 452.16,456.94 453.26,455.70 454.65,454.20 456.15,452.76 457.73,451.41 459.39,450.15 461.11,448.98 462.90,447.92 464.74,446.96 466.63,446.10 468.58,445.35 470.56,444.71 472.57,444.18 474.61,443.77 476.68,443.48 478.74,443.31 480.79,443.25 496.50,443.25"/>
    </edge>
    <edge id="n3_c3" from="n3" to="c3" priority="1" type="res_street" shape="515.00,445.00 515.00,412.71 514.96,410.75 514.85,408.79 514.65,406.83 514.38,404.89 514.04,402.96 513.62,401.04 513.12,399.14 512.55,397.26 511.91,395.40 511.19,393.58 510.41,391.78 509.55,390.01 508.62,388.28 507.63,386.59 506.57,384.93 505.45,383.32 504.27,381.76 503.02,380.24 501.72,378.77 500.36,377.36 494.64,371.64 493.28,370.23 491.98,368.76 490.73,367.24 489.55,365.68 488.43,364.07 487.37,362.41 486.38,360.72 485.45,358.99 484.59,357.22 483.81,355.42 483.09,353.60 482.45,351.74 481.88,349.86 481.38,347.96 480.96,346.04 480.62,344.11 480.35,342.17 480.15,340.21 480.04,338.25 480.00,336.29 480.00,335.97 480.03,334.03 480.13,332.09 480.28,330.16 480.50,328.23 480.78,326.31 481.13,324.40 481.53,322.50 482.00,320.62 482.52,318.76 483.11,316.91 483.75,315.08 484.46,313.27 485.22,311.49 486.04,309.73 486.92,308.00 487.85,306.30 488.84,304.63 489.87,302.99 495.13,295.01 496.16,293.37 497.15,291.70 498.08,290.00 498.96,288.27 499.78,286.51 500.54,284.73 501.25,282.92 501.89,281.09 502.48,279.24 503.00,277.38 503.47,275.50 503.87,273.60 504.22,271.69 504.50,269.77 504.72,267.84 504.87,265.91 504.97,263.97 505.00,262.03 505.00,230.00">
        <lane id="n3_c3_0" index="0" disallow="pedestrian custom1" speed="13.89" length="191.53" width="3.50" shape="513.25,426.50 513.25,412.71 513.21,410.82 513.11,408.93 512.91,407.04 512.65,405.16 512.32,403.30 511.92,401.45 511.44,399.62 510.88,397.80 510.27,396.01 509.57,394.25 508.82,392.51 507.99,390.81 507.09,389.14 506.14,387.50 505.11,385.90 504.03,384.35 502.90,382.84 501.69,381.38 500.43,379.96 499.11,378.59 493.40,372.87 491.99,371.42 490.65,369.90 489.36,368.32 488.13,366.71 486.97,365.04 485.88,363.32 484.85,361.58 483.89,359.79 483.00,357.95 482.19,356.09 481.45,354.21 480.78,352.28 480.20,350.34 479.68,348.37 479.24,346.38 478.89,344.38 478.61,342.38 478.41,340.35 478.29,338.32 478.25,336.32 478.25,335.95 478.28,333.97 478.38,331.98 478.54,329.99 478.76,328.00 479.05,326.03 479.41,324.06 479.82,322.11 480.31,320.17 480.84,318.26 481.45,316.36 482.11,314.47 482.84,312.61 483.62,310.78 484.47,308.96 485.37,307.18 486.33,305.43 487.35,303.72 488.40,302.04 493.67,294.05 494.67,292.46 495.63,290.83 496.53,289.18 497.39,287.50 498.18,285.80 498.92,284.07 499.61,282.31 500.23,280.54 500.80,278.74 501.31,276.93 501.76,275.11 502.15,273.26 502.49,271.41 502.76,269.54 502.98,267.67 503.12,265.80 503.22,263.91 503.25,262.02 503.25,250.60"/>
    </edge>
    <edge id="n3_e" from="n3" to="e" priority="1" type="res_street" shape="515.00,445.00 571.01,459.94 572.90,460.43 574.80,460.89 576.70,461.33 578.61,461.75 580.53,462.14 582.44,462.51 584.37,462.85 586.30,463.17 588.23,463.46 590.17,463.73 592.11,463.97 594.05,464.19 595.99,464.38 597.94,464.54 599.89,464.68 601.84,464.80 603.79,464.89 605.75,464.95 607.70,464.99 609.66,465.00 668.00,465.00 669.92,464.92 671.82,464.67 673.69,464.25 675.52,463.67 677.30,462.94 679.00,462.05 680.62,461.02 682.14,459.85 683.56,458.56 684.85,457.14 686.02,455.62 687.05,454.00 687.94,452.30 688.67,450.52 689.25,448.69 689.67,446.82 689.92,444.92 690.00,443.00 690.00,220.00">
        <lane id="n3_e_0" index="0" disallow="pedestrian custom1" speed="13.89" length="373.55" width="3.50" shape="532.54,447.87 571.46,458.25 573.33,458.73 575.20,459.19 577.09,459.62 578.97,460.04 580.87,460.42 582.76,460.79 584.66,461.13 586.57,461.44 588.48,461.73 590.40,461.99 592.32,462.23 594.23,462.45 596.15,462.64 598.07,462.80 600.01,462.93 601.93,463.05 603.86,463.14 605.79,463.20 607.72,463.24 609.66,463.25 668.00,463.25 669.77,463.17 671.51,462.95 673.23,462.56 674.92,462.02 676.56,461.35 678.12,460.53 679.61,459.59 681.02,458.51 682.32,457.32 683.51,456.02 684.59,454.61 685.53,453.12 686.35,451.56 687.02,449.92 687.56,448.23 687.95,446.51 688.17,444.77 688.25,442.96 688.25,238.50"/>
    </edge>
    <edge id="n3_n2" from="n3" to="n2" priority="1" type="res_street" shape="515.00,445.00 480.82,445.00 478.84,445.06 476.87,445.22 474.91,445.50 472.96,445.89 471.05,446.39 469.16,447.00 467.31,447.71 465.51,448.53 463.75,449.45 462.05,450.46 460.41,451.57 458.83,452.77 457.33,454.06 455.90,455.43 454.55,456.88 453.45,458.12 452.10,459.57 450.67,460.94 449.17,462.23 447.59,463.43 445.95,464.54 444.25,465.55 442.49,466.47 440.69,467.29 438.84,468.00 436.95,468.61 435.04,469.11 433.09,469.50 431.13,469.78 429.16,469.94 427.18,470.00 420.82,470.00 418.84,469.94 416.87,469.78 414.91,469.50 412.96,469.11 411.05,468.61 409.16,468.00 407.31,467.29 405.51,466.47 403.75,465.55 402.05,464.54 400.41,463.43 398.83,462.23 397.33,460.94 395.90,459.57 394.55,458.12 393.45,456.88 392.10,455.43 390.67,454.06 389.17,452.77 387.59,451.57 385.95,450.46 384.25,449.45 382.49,448.53 380.69,447.71 378.84,447.00 376.95,446.39 375.04,445.89 373.09,445.50 371.13,445.22 369.16,445.06 367.18,445.00 335.00,445.00">
        <lane id="n3_n2_0" index="0" disallow="pedestrian custom1" speed="13.89" length="157.89" width="3.50" shape="496.50,446.75 480.82,446.75 478.94,446.81 477.06,446.96 475.21,447.23 473.35,447.60 471.54,448.07 469.74,448.65 467.99,449.32 466.28,450.10 464.60,450.98 462.99,451.94 461.43,452.99 459.93,454.13 458.51,455.36 457.15,456.66 455.84,458.06 454.74,459.30 453.35,460.80 451.85,462.24 450.27,463.59 448.61,464.85 446.89,466.02 445.10,467.08 443.26,468.04 441.37,468.90 439.42,469.65 437.44,470.29 435.43,470.82 433.39,471.23 431.32,471.52 429.26,471.69 427.21,471.75 420.81,471.75 418.74,471.69 416.68,471.52 414.61,471.23 412.57,470.82 410.56,470.29 408.58,469.65 406.63,468.90 404.74,468.04 402.90,467.08 401.11,466.02 399.39,464.85 397.73,463.59 396.15,462.24 394.65,460.80 393.26,459.30 392.16,458.06 390.85,456.66 389.49,455.36 388.07,454.13 386.57,452.99 385.01,451.94 383.40,450.98 381.72,450.10 380.01,449.32 378.26,448.65 376.46,448.07 374.65,447.60 372.79,447.23 370.94,446.96 369.06,446.81 367.15,446.75 353.50,446.75"/>
    </edge>
    <edge id="s1_c1" from="s1" to="c1" priority="1" type="res_street" shape="175.00,0.00 175.00,46.00 174.98,47.97 174.94,49.95 174.85,51.92 174.74,53.89 174.59,55.86 174.42,57.82 174.21,59.79 173.96,61.75 173.69,63.70 173.38,65.65 173.04,67.60 172.67,69.53 172.27,71.47 171.83,73.39 171.37,75.31 170.87,77.22 170.34,79.12 169.78,81.01 169.19,82.90 168.56,84.77 167.91,86.63 167.23,88.49 166.51,90.33 165.77,92.15 159.23,107.85 158.49,109.67 157.77,111.51 157.09,113.37 156.44,115.23 155.81,117.10 155.22,118.99 154.66,120.88 154.13,122.78 153.63,124.69 153.17,126.61 152.73,128.53 152.33,130.47 151.96,132.40 151.62,134.35 151.31,136.30 151.04,138.25 150.79,140.21 150.58,142.18 150.41,144.14 150.26,146.11 150.15,148.08 150.06,150.05 150.02,152.03 150.00,154.00 150.00,225.00">
        <lane id="s1_c1_0" index="0" disallow="pedestrian custom1" speed="13.89" length="187.22" width="3.50" shape="176.75,20.25 176.75,46.00 176.73,48.00 176.69,50.01 176.60,52.01 176.49,54.01 176.33,56.00 176.16,57.99 175.95,59.99 175.69,61.98 175.42,63.96 175.11,65.94 174.76,67.92 174.39,69.87 173.98,71.84 173.53,73.79 173.07,75.74 172.56,77.68 172.02,79.60 171.45,81.52 170.85,83.44 170.22,85.34 169.56,87.22 168.87,89.11 168.14,90.98 167.39,92.82 160.85,108.52 160.12,110.32 159.41,112.13 158.74,113.96 158.10,115.80 157.47,117.64 156.89,119.50 156.34,121.36 155.82,123.24 155.33,125.12 154.87,127.01 154.44,128.90 154.05,130.81 153.68,132.72 153.35,134.64 153.04,136.56 152.77,138.48 152.53,140.41 152.32,142.35 152.15,144.28 152.01,146.23 151.90,148.17 151.81,150.11 151.77,152.06 151.75,154.01 151.75,203.72"/>
    </edge>
    <edge id="s1_s2" from="s1" to="s2" priority="2" type="res_parking" shape="175.00,0.00 232.19,-16.15 234.09,-16.67 235.99,-17.17 237.90,-17.64 239.82,-18.09 241.74,-18.51 243.67,-18.91 245.60,-19.28 247.54,-19.62 249.49,-19.94 251.43,-20.24 253.38,-20.51 255.34,-20.75 257.29,-20.97 259.25,-21.16 261.22,-21.33 263.18,-21.47 265.14,-21.59 267.11,-21.68 269.08,-21.74 271.05,-21.78 273.02,-21.79 274.99,-21.78 276.95,-21.74 278.92,-21.67 280.89,-21.58 282.86,-21.46 284.82,-21.32 286.78,-21.15 288.74,-20.96 345.00,-15.00">
        <lane id="s1_s2_0" index="0" allow="custom1" speed="13.89" length="137.11" width="2.50" shape="190.01,-9.18 230.90,-20.72 232.86,-21.26 234.82,-21.77 236.79,-22.26 238.77,-22.72 240.75,-23.16 242.74,-23.57 244.74,-23.95 246.75,-24.30 248.74,-24.63 250.74,-24.94 252.77,-25.22 254.79,-25.47 256.79,-25.69 258.82,-25.89 260.85,-26.07 262.87,-26.21 264.89,-26.33 266.93,-26.43 268.96,-26.49 270.99,-26.53 273.02,-26.54 275.05,-26.53 277.08,-26.49 279.11,-26.42 281.14,-26.32 283.17,-26.20 285.19,-26.06 287.21,-25.88 289.22,-25.69 325.33,-21.86"/>
        <lane id="s1_s2_1" index="1" disallow="pedestrian custom1" speed="13.89" length="137.11" width="3.50" shape="190.83,-6.29 231.71,-17.83 233.64,-18.36 235.56,-18.87 237.49,-19.34 239.43,-19.80 241.38,-20.22 243.33,-20.63 245.28,-21.00 247.25,-21.35 249.21,-21.67 251.18,-21.97 253.15,-22.25 255.14,-22.49 257.11,-22.71 259.09,-22.90 261.08,-23.07 263.06,-23.22 265.05,-23.34 267.04,-23.43 269.04,-23.49 271.03,-23.53 273.02,-23.54 275.01,-23.53 277.00,-23.49 278.99,-23.42 280.98,-23.33 282.98,-23.21 284.96,-23.06 286.94,-22.89 288.92,-22.70 325.02,-18.88"/>
    </edge>
    <edge id="s1_w" from="s1" to="w" priority="1" type="res_street" shape="175.00,0.00 20.00,0.00 18.04,0.10 16.10,0.38 14.19,0.86 12.35,1.52 10.57,2.36 8.89,3.37 7.31,4.54 5.86,5.86 4.54,7.31 3.37,8.89 2.36,10.57 1.52,12.35 0.86,14.19 0.38,16.10 0.10,18.04 0.00,20.00 0.00,215.00">
        <lane id="s1_w_0" index="0" disallow="pedestrian custom1" speed="13.89" length="333.19" width="3.50" shape="150.32,1.75 20.04,1.75 18.21,1.84 16.44,2.10 14.70,2.54 13.02,3.14 11.40,3.91 9.86,4.83 8.42,5.89 7.10,7.10 5.89,8.42 4.83,9.86 3.91,11.40 3.14,13.02 2.54,14.70 2.10,16.44 1.84,18.21 1.75,20.04 1.75,194.22"/>
    </edge>
    <edge id="s2_c2" from="s2" to="c2" priority="2" type="res_parking">
        <lane id="s2_c2_0" index="0" allow="custom1" speed="13.89" length="184.08" width="2.50" shape="350.20,5.17 354.29,189.21"/>
        <lane id="s2_c2_1" index="1" disallow="pedestrian custom1" speed="13.89" length="184.08" width="3.50" shape="347.20,5.23 351.29,189.27"/>
    </edge>
    <edge id="s2_s1" from="s2" to="s1" priority="2" type="res_parking" shape="345.00,-15.00 288.74,-20.96 286.78,-21.15 284.82,-21.32 282.86,-21.46 280.89,-21.58 278.92,-21.67 276.95,-21.74 274.99,-21.78 273.02,-21.79 271.05,-21.78 269.08,-21.74 267.11,-21.68 265.14,-21.59 263.18,-21.47 261.22,-21.33 259.25,-21.16 257.29,-20.97 255.34,-20.75 253.38,-20.51 251.43,-20.24 249.49,-19.94 247.54,-19.62 245.60,-19.28 243.67,-18.91 241.74,-18.51 239.82,-18.09 237.90,-17.64 235.99,-17.17 234.09,-16.67 232.19,-16.15 175.00,0.00">
        <lane id="s2_s1_0" index="0" allow="custom1" speed="13.89" length="134.64" width="2.50" shape="324.33,-12.41 288.24,-16.24 286.35,-16.42 284.45,-16.58 282.55,-16.72 280.64,-16.84 278.73,-16.92 276.82,-16.99 274.93,-17.03 273.02,-17.04 271.11,-17.03 269.20,-16.99 267.29,-16.93 265.39,-16.85 263.49,-16.73 261.59,-16.59 259.68,-16.43 257.79,-16.25 255.89,-16.03 253.99,-15.80 252.12,-15.54 250.24,-15.25 248.33,-14.94 246.46,-14.61 244.60,-14.25 242.73,-13.86 240.87,-13.46 239.01,-13.02 237.16,-12.57 235.32,-12.08 233.46,-11.57 192.60,-0.03"/>
        <lane id="s2_s1_1" index="1" disallow="pedestrian custom1" speed="13.89" length="134.64" width="3.50" shape="324.65,-15.40 288.56,-19.22 286.62,-19.41 284.68,-19.58 282.74,-19.71 280.80,-19.83 278.85,-19.92 276.90,-19.99 274.97,-20.03 273.02,-20.04 271.07,-20.03 269.12,-19.99 267.18,-19.93 265.23,-19.84 263.30,-19.72 261.36,-19.59 259.41,-19.42 257.47,-19.23 255.54,-19.01 253.61,-18.77 251.68,-18.51 249.77,-18.21 247.83,-17.89 245.92,-17.56 244.01,-17.19 242.10,-16.80 240.21,-16.38 238.31,-15.94 236.42,-15.47 234.54,-14.98 232.66,-14.46 191.78,-2.92"/>
    </edge>
    <edge id="s2_s3" from="s2" to="s3" priority="1" type="res_street" shape="345.00,-15.00 377.68,-15.00 379.66,-15.04 381.63,-15.17 383.60,-15.39 385.56,-15.70 387.50,-16.09 389.43,-16.56 391.33,-17.12 393.20,-17.76 395.04,-18.49 396.85,-19.29 398.63,-20.17 400.36,-21.13 402.05,-22.17 403.69,-23.28 404.31,-23.72 405.95,-24.83 407.64,-25.87 409.37,-26.83 411.15,-27.71 412.96,-28.51 414.80,-29.24 416.67,-29.88 418.57,-30.44 420.50,-30.91 422.44,-31.30 424.40,-31.61 426.37,-31.83 428.34,-31.96 430.32,-32.00 431.68,-32.00 433.66,-31.96 435.63,-31.83 437.60,-31.61 439.56,-31.30 441.50,-30.91 443.43,-30.44 445.33,-29.88 447.20,-29.24 449.04,-28.51 450.85,-27.71 452.63,-26.83 454.36,-25.87 456.05,-24.83 457.69,-23.72 458.31,-23.28 459.95,-22.17 461.64,-21.13 463.37,-20.17 465.15,-19.29 466.96,-18.49 468.80,-17.76 470.67,-17.12 472.57,-16.56 474.50,-16.09 476.44,-15.70 478.40,-15.39 480.37,-15.17 482.34,-15.04 484.32,-15.00 525.00,-15.00">
        <lane id="s2_s3_0" index="0" disallow="pedestrian custom1" speed="13.89" length="147.59" width="3.50" shape="366.08,-16.75 377.68,-16.75 379.58,-16.79 381.48,-16.91 383.37,-17.12 385.25,-17.42 387.12,-17.80 388.98,-18.25 390.80,-18.79 392.59,-19.40 394.36,-20.10 396.11,-20.88 397.82,-21.72 399.48,-22.64 401.10,-23.64 402.70,-24.72 403.32,-25.16 405.00,-26.30 406.76,-27.38 408.56,-28.38 410.41,-29.30 412.28,-30.12 414.19,-30.88 416.14,-31.55 418.12,-32.13 420.12,-32.62 422.13,-33.02 424.17,-33.34 426.22,-33.57 428.26,-33.71 430.30,-33.75 431.70,-33.75 433.74,-33.71 435.78,-33.57 437.83,-33.34 439.87,-33.02 441.88,-32.62 443.88,-32.13 445.86,-31.55 447.81,-30.88 449.72,-30.12 451.59,-29.30 453.44,-28.38 455.24,-27.38 457.00,-26.30 458.68,-25.16 459.30,-24.72 460.90,-23.64 462.52,-22.64 464.18,-21.72 465.89,-20.88 467.64,-20.10 469.41,-19.40 471.20,-18.79 473.02,-18.25 474.88,-17.80 476.75,-17.42 478.63,-17.12 480.52,-16.91 482.42,-16.79 484.34,-16.75 506.50,-16.75"/>
    </edge>
    <edge id="s3_c3" from="s3" to="c3" priority="1" type="res_street" shape="525.00,-15.00 525.00,40.92 525.06,42.88 525.26,44.83 525.57,46.76 526.02,48.67 526.59,50.54 527.28,52.38 528.08,54.16 529.01,55.89 530.04,57.56 544.92,79.88 545.98,81.53 546.99,83.21 547.94,84.93 548.83,86.67 549.67,88.45 550.45,90.24 551.17,92.07 551.83,93.91 552.43,95.78 552.96,97.66 553.44,99.57 553.85,101.48 554.20,103.41 554.49,105.35 554.71,107.30 554.87,109.25 554.97,111.21 555.00,113.17 555.00,116.03 554.97,118.02 554.87,120.01 554.70,122.00 554.47,123.98 554.17,125.95 553.81,127.92 553.38,129.86 552.89,131.80 552.34,133.71 551.72,135.61 551.03,137.48 550.29,139.33 549.49,141.15 548.62,142.95 547.70,144.72 546.71,146.45 545.67,148.16 544.58,149.82 543.43,151.45 542.22,153.04 540.97,154.59 539.66,156.10 538.30,157.56 536.90,158.97 535.45,160.34 533.96,161.66 532.42,162.93 530.84,164.15 529.22,165.31 527.56,166.42 525.87,167.48 519.57,171.26 517.94,172.31 516.39,173.46 514.91,174.70 513.52,176.04 512.22,177.47 511.01,178.97 509.90,180.56 508.89,182.20 508.00,183.92 507.21,185.68 506.54,187.49 505.99,189.34 505.56,191.23 505.25,193.13 505.06,195.06 505.00,196.99 505.00,230.00">
        <lane id="s3_c3_0" index="0" disallow="pedestrian custom1" speed="13.89" length="231.62" width="3.50" shape="526.75,3.50 526.75,40.92 526.81,42.76 527.00,44.60 527.29,46.42 527.71,48.21 528.25,49.98 528.90,51.71 529.65,53.39 530.53,55.02 531.51,56.62 546.38,78.91 547.47,80.61 548.51,82.34 549.49,84.11 550.40,85.90 551.26,87.73 552.07,89.57 552.81,91.45 553.49,93.35 554.11,95.28 554.65,97.21 555.14,99.17 555.57,101.14 555.93,103.12 556.23,105.12 556.45,107.13 556.62,109.13 556.72,111.15 556.75,113.16 556.75,116.04 556.72,118.08 556.62,120.13 556.44,122.18 556.20,124.21 555.90,126.24 555.53,128.27 555.08,130.26 554.58,132.26 554.01,134.22 553.37,136.18 552.66,138.11 551.90,140.01 551.08,141.88 550.18,143.73 549.24,145.56 548.22,147.34 547.15,149.09 546.03,150.80 544.84,152.48 543.60,154.12 542.31,155.71 540.96,157.27 539.56,158.77 538.12,160.22 536.63,161.63 535.10,162.99 533.51,164.30 531.88,165.55 530.22,166.75 528.51,167.89 526.79,168.97 520.48,172.75 518.94,173.75 517.47,174.83 516.08,176.00 514.78,177.26 513.55,178.61 512.41,180.02 511.36,181.52 510.41,183.06 509.58,184.68 508.83,186.34 508.20,188.04 507.68,189.78 507.28,191.57 506.99,193.36 506.81,195.17 506.75,197.02 506.75,208.50"/>
    </edge>
    <edge id="s3_e" from="s3" to="e" priority="1" type="res_street" shape="525.00,-15.00 590.63,-15.00 592.60,-14.98 594.57,-14.92 596.54,-14.83 598.50,-14.69 600.46,-14.52 602.42,-14.30 604.38,-14.05 606.33,-13.76 608.27,-13.43 610.20,-13.07 612.13,-12.66 614.05,-12.22 615.96,-11.74 617.86,-11.22 619.75,-10.67 621.63,-10.07 623.50,-9.44 625.35,-8.78 627.19,-8.08 629.02,-7.34 630.83,-6.56 632.63,-5.75 634.41,-4.91 636.17,-4.03 637.92,-3.11 639.64,-2.17 641.35,-1.18 643.04,-0.17 644.71,0.88 673.93,19.67 675.53,20.76 677.07,21.95 678.55,23.21 679.95,24.56 681.27,25.98 682.51,27.48 683.67,29.04 684.74,30.66 685.72,32.34 686.60,34.07 687.39,35.84 688.08,37.66 688.66,39.52 689.14,41.40 689.52,43.31 689.78,45.23 689.95,47.17 690.00,49.11 690.00,220.00">
        <lane id="s3_e_0" index="0" disallow="pedestrian custom1" speed="13.89" length="329.12" width="3.50" shape="543.50,-16.75 590.63,-16.75 592.64,-16.73 594.64,-16.67 596.64,-16.58 598.64,-16.43 600.63,-16.26 602.63,-16.04 604.62,-15.78 606.61,-15.49 608.58,-15.15 610.54,-14.79 612.51,-14.37 614.46,-13.92 616.40,-13.43 618.34,-12.90 620.26,-12.34 622.18,-11.73 624.07,-11.09 625.96,-10.42 627.83,-9.71 629.69,-8.95 631.54,-8.16 633.36,-7.34 635.17,-6.48 636.97,-5.59 638.75,-4.65 640.50,-3.70 642.24,-2.69 643.95,-1.66 645.65,-0.60 674.88,18.20 676.56,19.34 678.17,20.59 679.73,21.91 681.20,23.33 682.59,24.83 683.89,26.40 685.10,28.03 686.23,29.74 687.26,31.50 688.18,33.32 689.01,35.17 689.73,37.09 690.34,39.04 690.85,41.01 691.25,43.02 691.52,45.04 691.70,47.07 691.75,49.09 691.75,201.50"/>
    </edge>
    <edge id="s3_s2" from="s3" to="s2" priority="1" type="res_street" shape="525.00,-15.00 484.32,-15.00 482.34,-15.04 480.37,-15.17 478.40,-15.39 476.44,-15.70 474.50,-16.09 472.57,-16.56 470.67,-17.12 468.80,-17.76 466.96,-18.49 465.15,-19.29 463.37,-20.17 461.64,-21.13 459.95,-22.17 458.31,-23.28 457.69,-23.72 456.05,-24.83 454.36,-25.87 452.63,-26.83 450.85,-27.71 449.04,-28.51 447.20,-29.24 445.33,-29.88 443.43,-30.44 441.50,-30.91 439.56,-31.30 437.60,-31.61 435.63,-31.83 433.66,-31.96 431.68,-32.00 430.32,-32.00 428.34,-31.96 426.37,-31.83 424.40,-31.61 422.44,-31.30 420.50,-30.91 418.57,-30.44 416.67,-29.88 414.80,-29.24 412.96,-28.51 411.15,-27.71 409.37,-26.83 407.64,-25.87 405.95,-24.83 404.31,-23.72 403.69,-23.28 402.05,-22.17 400.36,-21.13 398.63,-20.17 396.85,-19.29 395.04,-18.49 393.20,-17.76 391.33,-17.12 389.43,-16.56 387.50,-16.09 385.56,-15.70 383.60,-15.39 381.63,-15.17 379.66,-15.04 377.68,-15.00 345.00,-15.00">
        <lane id="s3_s2_0" index="0" disallow="pedestrian custom1" speed="13.89" length="147.59" width="3.50" shape="506.50,-13.25 484.32,-13.25 482.26,-13.29 480.22,-13.43 478.17,-13.66 476.13,-13.98 474.12,-14.38 472.12,-14.87 470.14,-15.45 468.19,-16.12 466.28,-16.88 464.41,-17.70 462.56,-18.62 460.76,-19.62 459.00,-20.70 457.32,-21.84 456.70,-22.28 455.10,-23.36 453.48,-24.36 451.82,-25.28 450.11,-26.12 448.36,-26.90 446.59,-27.60 444.80,-28.21 442.98,-28.75 441.12,-29.20 439.25,-29.58 437.37,-29.88 435.48,-30.09 433.58,-30.21 431.66,-30.25 430.34,-30.25 428.42,-30.21 426.52,-30.09 424.63,-29.88 422.75,-29.58 420.88,-29.20 419.02,-28.75 417.20,-28.21 415.41,-27.60 413.64,-26.90 411.89,-26.12 410.18,-25.28 408.52,-24.36 406.90,-23.36 405.30,-22.28 404.68,-21.84 403.00,-20.70 401.24,-19.62 399.44,-18.62 397.59,-17.70 395.72,-16.88 393.81,-16.12 391.86,-15.45 389.88,-14.87 387.88,-14.38 385.87,-13.98 383.83,-13.66 381.78,-13.43 379.74,-13.29 377.70,-13.25 366.08,-13.25"/>
    </edge>
    <edge id="w_c1" from="w" to="c1" priority="2" type="res_parking">
        <lane id="w_c1_0" index="0" allow="custom1" speed="13.89" length="112.52" width="2.50" shape="19.18,211.52 131.45,219.00"/>
        <lane id="w_c1_1" index="1" disallow="pedestrian custom1" speed="13.89" length="112.52" width="3.50" shape="18.98,214.51 131.25,222.00"/>
    </edge>
    <edge id="w_n1" from="w" to="n1" priority="1" type="res_street" shape="0.00,215.00 0.00,257.11 -0.01,259.08 -0.05,261.06 -0.12,263.03 -0.21,265.01 -0.33,266.98 -0.47,268.95 -0.64,270.92 -0.83,272.88 -1.05,274.84 -1.30,276.80 -1.57,278.76 -1.87,280.71 -2.19,282.66 -2.54,284.61 -2.92,286.55 -3.32,288.48 -3.74,290.41 -4.19,292.33 -4.67,294.25 -5.17,296.16 -5.70,298.06 -6.25,299.96 -6.83,301.85 -18.17,338.15 -18.75,340.04 -19.30,341.94 -19.83,343.84 -20.33,345.75 -20.81,347.67 -21.26,349.59 -21.68,351.52 -22.08,353.45 -22.46,355.39 -22.81,357.34 -23.13,359.29 -23.43,361.24 -23.70,363.20 -23.95,365.16 -24.17,367.12 -24.36,369.08 -24.53,371.05 -24.67,373.02 -24.79,374.99 -24.88,376.97 -24.95,378.94 -24.99,380.92 -25.00,382.89 -25.00,425.00 -24.92,426.96 -24.69,428.91 -24.31,430.84 -23.78,432.73 -23.10,434.57 -22.28,436.35 -21.32,438.06 -20.23,439.69 -19.01,441.24 -17.68,442.68 -16.24,444.01 -14.69,445.23 -13.06,446.32 -11.35,447.28 -9.57,448.10 -7.73,448.78 -5.84,449.31 -3.91,449.69 -1.96,449.92 0.00,450.00 170.00,450.00">
        <lane id="w_n1_0" index="0" disallow="pedestrian custom1" speed="13.89" length="379.88" width="3.50" shape="1.75,236.25 1.75,257.11 1.74,259.10 1.70,261.11 1.63,263.10 1.54,265.10 1.42,267.10 1.27,269.09 1.10,271.08 0.91,273.06 0.69,275.05 0.43,277.03 0.16,279.01 -0.14,280.98 -0.47,282.96 -0.82,284.93 -1.20,286.90 -1.61,288.84 -2.03,290.80 -2.49,292.74 -2.97,294.68 -3.48,296.62 -4.02,298.54 -4.57,300.46 -5.16,302.37 -16.50,338.67 -17.07,340.54 -17.62,342.42 -18.14,344.30 -18.63,346.18 -19.11,348.08 -19.55,349.98 -19.97,351.88 -20.36,353.80 -20.74,355.71 -21.09,357.64 -21.40,359.56 -21.70,361.49 -21.97,363.43 -22.21,365.37 -22.43,367.30 -22.62,369.24 -22.79,371.19 -22.92,373.14 -23.04,375.08 -23.13,377.04 -23.20,378.99 -23.24,380.94 -23.25,382.89 -23.25,425.00 -23.17,426.82 -22.96,428.64 -22.61,430.43 -22.11,432.19 -21.48,433.90 -20.72,435.55 -19.83,437.14 -18.81,438.66 -17.68,440.10 -16.44,441.44 -15.10,442.68 -13.66,443.81 -12.14,444.83 -10.55,445.72 -8.90,446.48 -7.19,447.11 -5.43,447.61 -3.64,447.96 -1.82,448.17 0.04,448.25 151.50,448.25"/>
    </edge>
    <edge id="w_s1" from="w" to="s1" priority="1" type="res_street" shape="0.00,215.00 0.00,20.00 0.10,18.04 0.38,16.10 0.86,14.19 1.52,12.35 2.36,10.57 3.37,8.89 4.54,7.31 5.86,5.86 7.31,4.54 8.89,3.37 10.57,2.36 12.35,1.52 14.19,0.86 16.10,0.38 18.04,0.10 20.00,0.00 175.00,0.00">
        <lane id="w_s1_0" index="0" disallow="pedestrian custom1" speed="13.89" length="338.69" width="3.50" shape="-1.75,194.22 -1.75,19.96 -1.64,17.87 -1.34,15.76 -0.82,13.68 -0.10,11.68 0.81,9.74 1.91,7.92 3.19,6.20 4.62,4.62 6.20,3.19 7.92,1.91 9.74,0.81 11.68,-0.10 13.68,-0.82 15.76,-1.34 17.87,-1.64 19.96,-1.75 150.32,-1.75"/>
    </edge>

    <junction id="c1" type="priority" x="150.00" y="225.00" incLanes="n1_c1_0 c2_c1_0 c2_c1_1 s1_c1_0 w_c1_0 w_c1_1" intLanes=":c1_0_0 :c1_1_0 :c1_2_0 :c1_3_0 :c1_14_0 :c1_5_0 :c1_15_0 :c1_7_0 :c1_8_0 :c1_9_0 :c1_10_0 :c1_16_0 :c1_12_0 :c1_17_0" shape="146.50,245.78 153.50,245.78 153.70,242.61 154.28,239.79 155.26,237.30 156.63,235.16 158.39,233.36 160.55,231.90 163.09,230.78 166.03,230.00 169.36,229.57 168.46,217.60 165.32,217.65 162.55,217.30 160.15,216.56 158.12,215.41 156.45,213.87 155.16,211.93 154.24,209.59 153.68,206.85 153.50,203.72 146.50,203.72 146.32,206.86 145.76,209.61 144.84,211.96 143.54,213.92 141.88,215.48 139.85,216.64 137.45,217.41 134.67,217.78 131.53,217.76 130.73,229.73 134.04,230.13 136.96,230.88 139.49,231.98 141.63,233.42 143.39,235.20 144.75,237.33 145.72,239.80 146.31,242.62" radius="15.00">
        <request index="0"  response="00000000101000" foes="00001000101000" cont="0"/>
        <request index="1"  response="11110001101000" foes="11111001101000" cont="0"/>
        <request index="2"  response="11000111101000" foes="11000111101000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100010111" cont="0"/>
        <request index="4"  response="00000000001000" foes="10000100001000" cont="1"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01010000000000" foes="01010000000100" cont="0"/>
        <request index="8"  response="11010001111000" foes="11010001111100" cont="0"/>
        <request index="9"  response="11010001100011" foes="11010001100011" cont="0"/>
        <request index="10" response="00000000000000" foes="00101111000010" cont="0"/>
        <request index="11" response="00010000000000" foes="00010001000010" cont="1"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="c2" type="priority" x="350.00" y="210.00" incLanes="n2_c2_0 c3_c2_0 c3_c2_1 s2_c2_0 s2_c2_1 c1_c2_0 c1_c2_1" intLanes=":c2_0_0 :c2_1_0 :c2_2_0 :c2_3_0 :c2_18_0 :c2_19_0 :c2_6_0 :c2_20_0 :c2_8_0 :c2_9_0 :c2_10_0 :c2_11_0 :c2_12_0 :c2_13_0 :c2_14_0 :c2_21_0 :c2_16_0 :c2_22_0" shape="346.50,231.50 353.50,231.50 353.69,228.38 354.28,225.68 355.25,223.39 356.61,221.53 358.35,220.09 360.49,219.07 363.01,218.47 365.92,218.29 369.22,218.53 370.76,206.63 367.63,206.03 364.87,205.10 362.46,203.84 360.41,202.23 358.72,200.30 357.38,198.02 356.41,195.41 355.79,192.46 355.54,189.18 343.54,189.45 343.43,192.61 342.93,195.43 342.06,197.90 340.82,200.04 339.19,201.83 337.19,203.27 334.81,204.38 332.05,205.14 328.92,205.56 329.81,217.53 333.32,217.46 336.41,217.79 339.08,218.53 341.35,219.67 343.20,221.22 344.65,223.18 345.68,225.55 346.29,228.32" radius="15.00">
        <request index="0"  response="000000000001001000" foes="000001001001001000" cont="0"/>
        <request index="1"  response="111100000011011000" foes="111101001011011000" cont="0"/>
        <request index="2"  response="110000110011011000" foes="110000110011011000" cont="0"/>
        <request index="3"  response="000000000000000000" foes="100000101000100111" cont="0"/>
        <request index="4"  response="011110000001000000" foes="011111101001100110" cont="1"/>
        <request index="5"  response="000000000000011000" foes="100000100000011000" cont="1"/>
        <request index="6"  response="000000000000000000" foes="100001101000010111" cont="0"/>
        <request index="7"  response="011100000000000000" foes="011101101000000110" cont="1"/>
        <request index="8"  response="000100000000000000" foes="000100000000000000" cont="0"/>
        <request index="9"  response="110100100011011011" foes="110100110011011011" cont="0"/>
        <request index="10" response="010100001000000000" foes="010100001000000100" cont="0"/>
        <request index="11" response="110100000011111000" foes="110100001011111100" cont="0"/>
        <request index="12" response="110100000011010011" foes="110100000011010011" cont="0"/>
        <request index="13" response="000000000000000000" foes="000000000000010000" cont="0"/>
        <request index="14" response="000000000000000000" foes="001001111110010010" cont="0"/>
        <request index="15" response="000100000000000000" foes="000100000010010010" cont="1"/>
        <request index="16" response="000000000000000000" foes="000001111010010110" cont="0"/>
        <request index="17" response="000000000001101000" foes="000001101001101110" cont="1"/>
    </junction>
    <junction id="c3" type="priority" x="505.00" y="230.00" incLanes="n3_c3_0 e_c3_0 s3_c3_0 c2_c3_0 c2_c3_1" intLanes=":c3_0_0 :c3_1_0 :c3_2_0 :c3_3_0 :c3_4_0 :c3_12_0 :c3_6_0 :c3_7_0 :c3_8_0 :c3_9_0 :c3_10_0 :c3_13_0" shape="501.50,250.60 508.50,250.60 508.69,247.01 509.24,243.84 510.17,241.10 511.46,238.78 513.13,236.88 515.17,235.40 517.57,234.34 520.35,233.71 523.50,233.50 523.50,226.50 520.35,226.28 517.57,225.61 515.17,224.50 513.13,222.94 511.46,220.94 510.17,218.50 509.24,215.61 508.69,212.28 508.50,208.50 501.50,208.50 501.32,211.62 500.77,214.33 499.85,216.62 498.56,218.49 496.91,219.94 494.89,220.98 492.50,221.60 489.75,221.80 486.62,221.58 485.09,233.48 488.53,234.11 491.57,235.06 494.21,236.32 496.43,237.91 498.26,239.81 499.68,242.03 500.69,244.57 501.30,247.42" radius="15.00">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="e" type="priority" x="690.00" y="220.00" incLanes="n3_e_0 s3_e_0 c3_e_0" intLanes=":e_0_0 :e_1_0 :e_2_0 :e_6_0 :e_4_0 :e_5_0" shape="686.50,238.50 693.50,238.50 693.50,201.50 686.50,201.50 686.31,204.65 685.76,207.43 684.83,209.83 683.54,211.87 681.87,213.54 679.83,214.83 677.43,215.76 674.65,216.31 671.50,216.50 671.50,223.50 674.65,223.69 677.43,224.24 679.83,225.17 681.87,226.46 683.54,228.13 684.83,230.17 685.76,232.57 686.31,235.35" radius="15.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="170.00" y="450.00" incLanes="n2_n1_0 n2_n1_1 c1_n1_0 w_n1_0" intLanes=":n1_0_0 :n1_6_0 :n1_2_0 :n1_3_0 :n1_4_0 :n1_5_0" shape="187.23,457.75 188.43,445.81 185.29,445.31 182.53,444.48 180.13,443.32 178.11,441.82 176.45,439.98 175.16,437.82 174.24,435.32 173.68,432.49 173.50,429.32 166.50,429.32 166.31,432.93 165.76,436.11 164.83,438.86 163.54,441.20 161.87,443.11 159.83,444.59 157.43,445.65 154.65,446.29 151.50,446.50 151.50,453.50 156.87,453.59 161.20,453.83 164.78,454.20 167.91,454.68 170.89,455.24 174.01,455.85 177.58,456.49 181.88,457.13" radius="15.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="335.00" y="445.00" incLanes="n3_n2_0 c2_n2_0 n1_n2_0 n1_n2_1" intLanes=":n2_0_0 :n2_6_0 :n2_2_0 :n2_3_0 :n2_4_0 :n2_5_0" shape="353.50,448.50 353.50,441.50 350.35,441.29 347.57,440.66 345.17,439.61 343.13,438.14 341.46,436.24 340.17,433.93 339.24,431.20 338.69,428.04 338.50,424.47 331.50,424.47 331.32,427.64 330.77,430.50 329.85,433.05 328.57,435.28 326.92,437.20 324.91,438.81 322.53,440.10 319.78,441.07 316.67,441.73 318.49,453.59 323.71,452.72 327.92,451.87 331.40,451.09 334.46,450.37 337.38,449.74 340.45,449.23 343.96,448.83 348.22,448.59" radius="15.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="515.00" y="445.00" incLanes="e_n3_0 c3_n3_0 n2_n3_0" intLanes=":n3_0_0 :n3_6_0 :n3_2_0 :n3_3_0 :n3_4_0 :n3_5_0" shape="531.19,452.94 532.99,446.18 529.95,445.17 527.27,443.87 524.94,442.27 522.97,440.38 521.36,438.19 520.11,435.71 519.22,432.94 518.68,429.87 518.50,426.50 511.50,426.50 511.31,429.65 510.76,432.43 509.83,434.83 508.54,436.87 506.87,438.54 504.83,439.83 502.43,440.76 499.65,441.31 496.50,441.50 496.50,448.50 501.74,448.50 505.98,448.54 509.51,448.65 512.60,448.87 515.53,449.23 518.57,449.79 522.01,450.56 526.13,451.60" radius="15.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="s1" type="priority" x="175.00" y="0.00" incLanes="c1_s1_0 s2_s1_0 s2_s1_1 w_s1_0" intLanes=":s1_0_0 :s1_1_0 :s1_2_0 :s1_3_0 :s1_4_0 :s1_6_0" shape="171.50,20.25 178.50,20.25 178.68,17.05 179.21,14.12 180.10,11.46 181.35,9.07 182.96,6.95 184.92,5.10 187.23,3.52 189.91,2.21 192.94,1.17 189.67,-10.38 183.92,-8.71 179.26,-7.32 175.37,-6.18 171.93,-5.28 168.62,-4.58 165.13,-4.08 161.12,-3.74 156.29,-3.56 150.32,-3.50 150.32,3.50 154.76,3.71 158.69,4.33 162.08,5.36 164.96,6.81 167.32,8.67 169.15,10.94 170.45,13.63 171.24,16.73" radius="15.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="s2" type="priority" x="345.00" y="-15.00" incLanes="c2_s2_0 c2_s2_1 s3_s2_0 s1_s2_0 s1_s2_1" intLanes=":s2_0_0 :s2_0_1 :s2_8_0 :s2_3_0 :s2_4_0 :s2_5_0 :s2_6_0 :s2_7_0" shape="339.45,5.41 351.45,5.14 351.56,1.65 352.04,-1.43 352.91,-4.10 354.16,-6.36 355.78,-8.21 357.79,-9.65 360.17,-10.68 362.94,-11.29 366.08,-11.50 366.08,-18.50 359.97,-18.59 355.05,-18.83 350.98,-19.21 347.42,-19.71 344.04,-20.30 340.49,-20.95 336.43,-21.65 331.54,-22.38 325.47,-23.10 324.20,-11.17 327.34,-10.65 330.11,-9.80 332.53,-8.63 334.58,-7.11 336.28,-5.27 337.61,-3.10 338.58,-0.60 339.20,2.24" radius="15.00">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11100000" foes="11110000" cont="1"/>
        <request index="3" response="10100000" foes="10100000" cont="0"/>
        <request index="4" response="10100110" foes="10100110" cont="0"/>
        <request index="5" response="01000000" foes="01011100" cont="0"/>
        <request index="6" response="00000000" foes="00100100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="s3" type="priority" x="525.00" y="-15.00" incLanes="c3_s3_0 e_s3_0 s2_s3_0" intLanes=":s3_0_0 :s3_1_0 :s3_2_0 :s3_3_0 :s3_4_0 :s3_6_0" shape="521.50,3.50 528.50,3.50 528.69,0.35 529.24,-2.43 530.17,-4.83 531.46,-6.87 533.13,-8.54 535.17,-9.83 537.57,-10.76 540.35,-11.31 543.50,-11.50 543.50,-18.50 506.50,-18.50 506.50,-11.50 509.65,-11.31 512.43,-10.76 514.83,-9.83 516.87,-8.54 518.54,-6.87 519.83,-4.83 520.76,-2.43 521.31,0.35" radius="15.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="w" type="priority" x="0.00" y="215.00" incLanes="n1_w_0 c1_w_0 c1_w_1 s1_w_0" intLanes=":w_0_0 :w_1_0 :w_2_0 :w_3_0 :w_4_0 :w_5_0" shape="-3.50,236.25 3.50,236.25 3.68,233.11 4.24,230.37 5.16,228.02 6.46,226.07 8.12,224.52 10.15,223.36 12.55,222.59 15.33,222.22 18.47,222.24 19.27,210.27 15.96,209.87 13.04,209.12 10.51,208.02 8.37,206.58 6.61,204.80 5.25,202.67 4.28,200.20 3.69,197.38 3.50,194.22 -3.50,194.22" radius="15.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>

    <junction id=":c1_14_0" type="internal" x="163.09" y="226.48" incLanes=":c1_4_0 c2_c1_0" intLanes=":c1_3_0 :c1_8_0 :c1_13_0"/>
    <junction id=":c1_15_0" type="internal" x="161.48" y="224.90" incLanes=":c1_6_0 w_c1_0 w_c1_1" intLanes=":c1_1_0 :c1_2_0 :c1_8_0 :c1_9_0 :c1_10_0 :c1_11_0 :c1_12_0"/>
    <junction id=":c1_16_0" type="internal" x="137.78" y="221.48" incLanes=":c1_11_0 w_c1_0" intLanes=":c1_1_0 :c1_6_0 :c1_10_0"/>
    <junction id=":c1_17_0" type="internal" x="137.83" y="223.14" incLanes=":c1_13_0 c2_c1_0 c2_c1_1" intLanes=":c1_1_0 :c1_2_0 :c1_3_0 :c1_4_0 :c1_5_0 :c1_8_0 :c1_9_0"/>
    <junction id=":c2_18_0" type="internal" x="355.48" y="212.46" incLanes=":c2_4_0 c1_c2_0 c1_c2_1" intLanes=":c2_1_0 :c2_2_0 :c2_6_0 :c2_9_0 :c2_11_0 :c2_12_0 :c2_13_0 :c2_14_0 :c2_15_0 :c2_16_0"/>
    <junction id=":c2_19_0" type="internal" x="362.47" y="214.45" incLanes=":c2_5_0 c3_c2_0" intLanes=":c2_3_0 :c2_4_0 :c2_11_0 :c2_17_0"/>
    <junction id=":c2_20_0" type="internal" x="363.26" y="212.84" incLanes=":c2_7_0 c1_c2_0 c1_c2_1" intLanes=":c2_1_0 :c2_2_0 :c2_9_0 :c2_11_0 :c2_12_0 :c2_13_0 :c2_14_0 :c2_15_0 :c2_16_0"/>
    <junction id=":c2_21_0" type="internal" x="335.49" y="208.70" incLanes=":c2_15_0 c1_c2_0" intLanes=":c2_1_0 :c2_4_0 :c2_7_0 :c2_14_0"/>
    <junction id=":c2_22_0" type="internal" x="337.88" y="210.30" incLanes=":c2_17_0 c3_c2_0 c3_c2_1" intLanes=":c2_1_0 :c2_2_0 :c2_3_0 :c2_5_0 :c2_6_0 :c2_9_0 :c2_11_0 :c2_12_0"/>
    <junction id=":c3_12_0" type="internal" x="515.93" y="230.69" incLanes=":c3_5_0 c2_c3_1" intLanes=":c3_1_0 :c3_2_0 :c3_7_0 :c3_8_0 :c3_9_0 :c3_10_0"/>
    <junction id=":c3_13_0" type="internal" x="492.66" y="227.33" incLanes=":c3_11_0 e_c3_0" intLanes=":c3_1_0 :c3_2_0 :c3_3_0 :c3_4_0 :c3_7_0 :c3_8_0"/>
    <junction id=":e_6_0" type="internal" x="690.92" y="208.73" incLanes=":e_3_0 n3_e_0" intLanes=":e_0_0 :e_1_0 :e_5_0"/>
    <junction id=":n1_6_0" type="internal" x="181.24" y="452.15" incLanes=":n1_1_0 w_n1_0" intLanes=":n1_3_0 :n1_4_0 :n1_5_0"/>
    <junction id=":n2_6_0" type="internal" x="347.33" y="446.10" incLanes=":n2_1_0 n1_n2_1" intLanes=":n2_3_0 :n2_4_0 :n2_5_0"/>
    <junction id=":n3_6_0" type="internal" x="526.67" y="449.46" incLanes=":n3_1_0 n2_n3_0" intLanes=":n3_3_0 :n3_4_0 :n3_5_0"/>
    <junction id=":s1_6_0" type="internal" x="157.37" y="-1.24" incLanes=":s1_5_0 s2_s1_1" intLanes=":s1_1_0 :s1_2_0 :s1_3_0"/>
    <junction id=":s2_8_0" type="internal" x="344.01" y="0.03" incLanes=":s2_2_0 s1_s2_0 s1_s2_1" intLanes=":s2_4_0 :s2_5_0 :s2_6_0 :s2_7_0"/>
    <junction id=":s3_6_0" type="internal" x="513.73" y="-15.92" incLanes=":s3_5_0 e_s3_0" intLanes=":s3_1_0 :s3_2_0 :s3_3_0"/>

    <connection from="c1_c2" to="c2_s2" fromLane="0" toLane="0" via=":c2_13_0" dir="r" state="M"/>
    <connection from="c1_c2" to="c2_c3" fromLane="0" toLane="0" via=":c2_14_0" dir="s" state="M"/>
    <connection from="c1_c2" to="c2_s2" fromLane="1" toLane="1" via=":c2_15_0" dir="r" state="m"/>
    <connection from="c1_c2" to="c2_c3" fromLane="1" toLane="1" via=":c2_16_0" dir="s" state="M"/>
    <connection from="c1_c2" to="c2_n2" fromLane="1" toLane="0" via=":c2_17_0" dir="l" state="m"/>
    <connection from="c1_n1" to="n1_n2" fromLane="0" toLane="1" via=":n1_2_0" dir="r" state="m"/>
    <connection from="c1_n1" to="n1_w" fromLane="0" toLane="0" via=":n1_3_0" dir="l" state="m"/>
    <connection from="c1_s1" to="s1_w" fromLane="0" toLane="0" via=":s1_0_0" dir="r" state="m"/>
    <connection from="c1_s1" to="s1_s2" fromLane="0" toLane="1" via=":s1_1_0" dir="l" state="m"/>
    <connection from="c1_w" to="w_n1" fromLane="1" toLane="0" via=":w_2_0" dir="r" state="M"/>
    <connection from="c1_w" to="w_s1" fromLane="1" toLane="0" via=":w_3_0" dir="l" state="M"/>
    <connection from="c2_c1" to="c1_w" fromLane="0" toLane="0" via=":c1_3_0" dir="s" state="M"/>
    <connection from="c2_c1" to="c1_n1" fromLane="1" toLane="0" via=":c1_4_0" dir="r" state="m"/>
    <connection from="c2_c1" to="c1_w" fromLane="1" toLane="1" via=":c1_5_0" dir="s" state="M"/>
    <connection from="c2_c1" to="c1_s1" fromLane="1" toLane="0" via=":c1_6_0" dir="l" state="m"/>
    <connection from="c2_c3" to="c3_s3" fromLane="1" toLane="0" via=":c3_9_0" dir="r" state="M"/>
    <connection from="c2_c3" to="c3_e" fromLane="1" toLane="0" via=":c3_10_0" dir="s" state="M"/>
    <connection from="c2_c3" to="c3_n3" fromLane="1" toLane="0" via=":c3_11_0" dir="l" state="m"/>
    <connection from="c2_n2" to="n2_n3" fromLane="0" toLane="0" via=":n2_2_0" dir="r" state="m"/>
    <connection from="c2_n2" to="n2_n1" fromLane="0" toLane="1" via=":n2_3_0" dir="l" state="m"/>
    <connection from="c2_s2" to="s2_s1" fromLane="0" toLane="0" via=":s2_0_0" dir="r" state="M"/>
    <connection from="c2_s2" to="s2_s1" fromLane="1" toLane="1" via=":s2_0_1" dir="r" state="M"/>
    <connection from="c2_s2" to="s2_s3" fromLane="1" toLane="0" via=":s2_2_0" dir="l" state="m"/>
    <connection from="c3_c2" to="c2_c1" fromLane="0" toLane="0" via=":c2_3_0" dir="s" state="M"/>
    <connection from="c3_c2" to="c2_s2" fromLane="0" toLane="0" via=":c2_4_0" dir="l" state="m"/>
    <connection from="c3_c2" to="c2_n2" fromLane="1" toLane="0" via=":c2_5_0" dir="r" state="m"/>
    <connection from="c3_c2" to="c2_c1" fromLane="1" toLane="1" via=":c2_6_0" dir="s" state="M"/>
    <connection from="c3_c2" to="c2_s2" fromLane="1" toLane="1" via=":c2_7_0" dir="l" state="m"/>
    <connection from="c3_e" to="e_s3" fromLane="0" toLane="0" via=":e_4_0" dir="r" state="m"/>
    <connection from="c3_e" to="e_n3" fromLane="0" toLane="0" via=":e_5_0" dir="l" state="m"/>
    <connection from="c3_n3" to="n3_e" fromLane="0" toLane="0" via=":n3_2_0" dir="r" state="m"/>
    <connection from="c3_n3" to="n3_n2" fromLane="0" toLane="0" via=":n3_3_0" dir="l" state="m"/>
    <connection from="c3_s3" to="s3_s2" fromLane="0" toLane="0" via=":s3_0_0" dir="r" state="m"/>
    <connection from="c3_s3" to="s3_e" fromLane="0" toLane="0" via=":s3_1_0" dir="l" state="m"/>
    <connection from="e_c3" to="c3_n3" fromLane="0" toLane="0" via=":c3_3_0" dir="r" state="M"/>
    <connection from="e_c3" to="c3_c2" fromLane="0" toLane="1" via=":c3_4_0" dir="s" state="M"/>
    <connection from="e_c3" to="c3_s3" fromLane="0" toLane="0" via=":c3_5_0" dir="l" state="m"/>
    <connection from="e_n3" to="n3_n2" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="e_n3" to="n3_c3" fromLane="0" toLane="0" via=":n3_1_0" dir="l" state="m"/>
    <connection from="e_s3" to="s3_c3" fromLane="0" toLane="0" via=":s3_2_0" dir="r" state="M"/>
    <connection from="e_s3" to="s3_s2" fromLane="0" toLane="0" via=":s3_3_0" dir="s" state="M"/>
    <connection from="n1_c1" to="c1_w" fromLane="0" toLane="1" via=":c1_0_0" dir="r" state="m"/>
    <connection from="n1_c1" to="c1_s1" fromLane="0" toLane="0" via=":c1_1_0" dir="s" state="m"/>
    <connection from="n1_c1" to="c1_c2" fromLane="0" toLane="1" via=":c1_2_0" dir="l" state="m"/>
    <connection from="n1_n2" to="n2_c2" fromLane="1" toLane="0" via=":n2_4_0" dir="r" state="M"/>
    <connection from="n1_n2" to="n2_n3" fromLane="1" toLane="0" via=":n2_5_0" dir="s" state="M"/>
    <connection from="n1_w" to="w_s1" fromLane="0" toLane="0" via=":w_0_0" dir="s" state="m"/>
    <connection from="n1_w" to="w_c1" fromLane="0" toLane="1" via=":w_1_0" dir="l" state="m"/>
    <connection from="n2_c2" to="c2_c1" fromLane="0" toLane="1" via=":c2_0_0" dir="r" state="m"/>
    <connection from="n2_c2" to="c2_s2" fromLane="0" toLane="1" via=":c2_1_0" dir="s" state="m"/>
    <connection from="n2_c2" to="c2_c3" fromLane="0" toLane="1" via=":c2_2_0" dir="l" state="m"/>
    <connection from="n2_n1" to="n1_w" fromLane="1" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="n2_n1" to="n1_c1" fromLane="1" toLane="0" via=":n1_1_0" dir="l" state="m"/>
    <connection from="n2_n3" to="n3_c3" fromLane="0" toLane="0" via=":n3_4_0" dir="r" state="M"/>
    <connection from="n2_n3" to="n3_e" fromLane="0" toLane="0" via=":n3_5_0" dir="s" state="M"/>
    <connection from="n3_c3" to="c3_c2" fromLane="0" toLane="1" via=":c3_0_0" dir="r" state="m"/>
    <connection from="n3_c3" to="c3_s3" fromLane="0" toLane="0" via=":c3_1_0" dir="s" state="m"/>
    <connection from="n3_c3" to="c3_e" fromLane="0" toLane="0" via=":c3_2_0" dir="l" state="m"/>
    <connection from="n3_e" to="e_c3" fromLane="0" toLane="0" via=":e_0_0" dir="r" state="M"/>
    <connection from="n3_e" to="e_s3" fromLane="0" toLane="0" via=":e_1_0" dir="s" state="M"/>
    <connection from="n3_n2" to="n2_n1" fromLane="0" toLane="1" via=":n2_0_0" dir="s" state="M"/>
    <connection from="n3_n2" to="n2_c2" fromLane="0" toLane="0" via=":n2_1_0" dir="l" state="m"/>
    <connection from="s1_c1" to="c1_c2" fromLane="0" toLane="1" via=":c1_7_0" dir="r" state="m"/>
    <connection from="s1_c1" to="c1_n1" fromLane="0" toLane="0" via=":c1_8_0" dir="s" state="m"/>
    <connection from="s1_c1" to="c1_w" fromLane="0" toLane="1" via=":c1_9_0" dir="l" state="m"/>
    <connection from="s1_s2" to="s2_c2" fromLane="0" toLane="0" via=":s2_5_0" dir="l" state="m"/>
    <connection from="s1_s2" to="s2_s3" fromLane="1" toLane="0" via=":s2_6_0" dir="s" state="M"/>
    <connection from="s1_s2" to="s2_c2" fromLane="1" toLane="1" via=":s2_7_0" dir="l" state="M"/>
    <connection from="s1_w" to="w_c1" fromLane="0" toLane="1" via=":w_4_0" dir="r" state="M"/>
    <connection from="s1_w" to="w_n1" fromLane="0" toLane="0" via=":w_5_0" dir="s" state="m"/>
    <connection from="s2_c2" to="c2_c3" fromLane="0" toLane="0" via=":c2_8_0" dir="r" state="m"/>
    <connection from="s2_c2" to="c2_c1" fromLane="0" toLane="0" via=":c2_9_0" dir="l" state="m"/>
    <connection from="s2_c2" to="c2_c3" fromLane="1" toLane="1" via=":c2_10_0" dir="r" state="m"/>
    <connection from="s2_c2" to="c2_n2" fromLane="1" toLane="0" via=":c2_11_0" dir="s" state="m"/>
    <connection from="s2_c2" to="c2_c1" fromLane="1" toLane="1" via=":c2_12_0" dir="l" state="m"/>
    <connection from="s2_s1" to="s1_c1" fromLane="1" toLane="0" via=":s1_2_0" dir="r" state="M"/>
    <connection from="s2_s1" to="s1_w" fromLane="1" toLane="0" via=":s1_3_0" dir="s" state="M"/>
    <connection from="s2_s3" to="s3_e" fromLane="0" toLane="0" via=":s3_4_0" dir="s" state="M"/>
    <connection from="s2_s3" to="s3_c3" fromLane="0" toLane="0" via=":s3_5_0" dir="l" state="m"/>
    <connection from="s3_c3" to="c3_e" fromLane="0" toLane="0" via=":c3_6_0" dir="r" state="m"/>
    <connection from="s3_c3" to="c3_n3" fromLane="0" toLane="0" via=":c3_7_0" dir="s" state="m"/>
    <connection from="s3_c3" to="c3_c2" fromLane="0" toLane="1" via=":c3_8_0" dir="l" state="m"/>
    <connection from="s3_e" to="e_n3" fromLane="0" toLane="0" via=":e_2_0" dir="s" state="M"/>
    <connection from="s3_e" to="e_c3" fromLane="0" toLane="0" via=":e_3_0" dir="l" state="m"/>
    <connection from="s3_s2" to="s2_c2" fromLane="0" toLane="1" via=":s2_3_0" dir="r" state="m"/>
    <connection from="s3_s2" to="s2_s1" fromLane="0" toLane="1" via=":s2_4_0" dir="s" state="m"/>
    <connection from="w_c1" to="c1_c2" fromLane="0" toLane="0" via=":c1_10_0" dir="s" state="M"/>
    <connection from="w_c1" to="c1_s1" fromLane="1" toLane="0" via=":c1_11_0" dir="r" state="m"/>
    <connection from="w_c1" to="c1_c2" fromLane="1" toLane="1" via=":c1_12_0" dir="s" state="M"/>
    <connection from="w_c1" to="c1_n1" fromLane="1" toLane="0" via=":c1_13_0" dir="l" state="m"/>
    <connection from="w_n1" to="n1_c1" fromLane="0" toLane="0" via=":n1_4_0" dir="r" state="M"/>
    <connection from="w_n1" to="n1_n2" fromLane="0" toLane="1" via=":n1_5_0" dir="s" state="M"/>
    <connection from="w_s1" to="s1_s2" fromLane="0" toLane="1" via=":s1_4_0" dir="s" state="M"/>
    <connection from="w_s1" to="s1_c1" fromLane="0" toLane="0" via=":s1_5_0" dir="l" state="m"/>

    <connection from=":c1_0" to="c1_w" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c1_1" to="c1_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_2" to="c1_c2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c1_3" to="c1_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_4" to="c1_n1" fromLane="0" toLane="0" via=":c1_14_0" dir="r" state="m"/>
    <connection from=":c1_14" to="c1_n1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c1_5" to="c1_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1_6" to="c1_s1" fromLane="0" toLane="0" via=":c1_15_0" dir="l" state="m"/>
    <connection from=":c1_15" to="c1_s1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":c1_7" to="c1_c2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c1_8" to="c1_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_9" to="c1_w" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c1_10" to="c1_c2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_11" to="c1_s1" fromLane="0" toLane="0" via=":c1_16_0" dir="r" state="m"/>
    <connection from=":c1_16" to="c1_s1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c1_12" to="c1_c2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1_13" to="c1_n1" fromLane="0" toLane="0" via=":c1_17_0" dir="l" state="m"/>
    <connection from=":c1_17" to="c1_n1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":c2_0" to="c2_c1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c2_1" to="c2_s2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2_2" to="c2_c3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2_3" to="c2_c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_4" to="c2_s2" fromLane="0" toLane="0" via=":c2_18_0" dir="l" state="m"/>
    <connection from=":c2_18" to="c2_s2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":c2_5" to="c2_n2" fromLane="0" toLane="0" via=":c2_19_0" dir="r" state="m"/>
    <connection from=":c2_19" to="c2_n2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c2_6" to="c2_c1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2_7" to="c2_s2" fromLane="0" toLane="1" via=":c2_20_0" dir="l" state="m"/>
    <connection from=":c2_20" to="c2_s2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2_8" to="c2_c3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c2_9" to="c2_c1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":c2_10" to="c2_c3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c2_11" to="c2_n2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_12" to="c2_c1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2_13" to="c2_s2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c2_14" to="c2_c3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_15" to="c2_s2" fromLane="0" toLane="1" via=":c2_21_0" dir="r" state="m"/>
    <connection from=":c2_21" to="c2_s2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c2_16" to="c2_c3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2_17" to="c2_n2" fromLane="0" toLane="0" via=":c2_22_0" dir="l" state="m"/>
    <connection from=":c2_22" to="c2_n2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":c3_0" to="c3_c2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c3_1" to="c3_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_2" to="c3_e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":c3_3" to="c3_n3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c3_4" to="c3_c2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3_5" to="c3_s3" fromLane="0" toLane="0" via=":c3_12_0" dir="l" state="m"/>
    <connection from=":c3_12" to="c3_s3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":c3_6" to="c3_e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c3_7" to="c3_n3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_8" to="c3_c2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c3_9" to="c3_s3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":c3_10" to="c3_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_11" to="c3_n3" fromLane="0" toLane="0" via=":c3_13_0" dir="l" state="m"/>
    <connection from=":c3_13" to="c3_n3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":e_0" to="e_c3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":e_1" to="e_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_2" to="e_n3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_3" to="e_c3" fromLane="0" toLane="0" via=":e_6_0" dir="l" state="m"/>
    <connection from=":e_6" to="e_c3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":e_4" to="e_s3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":e_5" to="e_n3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_0" to="n1_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1" to="n1_c1" fromLane="0" toLane="0" via=":n1_6_0" dir="l" state="m"/>
    <connection from=":n1_6" to="n1_c1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_2" to="n1_n2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n1_3" to="n1_w" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n1_4" to="n1_c1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n1_5" to="n1_n2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n2_0" to="n2_n1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n2_1" to="n2_c2" fromLane="0" toLane="0" via=":n2_6_0" dir="l" state="m"/>
    <connection from=":n2_6" to="n2_c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n2_2" to="n2_n3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_3" to="n2_n1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n2_4" to="n2_c2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n2_5" to="n2_n3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="n3_n2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1" to="n3_c3" fromLane="0" toLane="0" via=":n3_6_0" dir="l" state="m"/>
    <connection from=":n3_6" to="n3_c3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_2" to="n3_e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_3" to="n3_n2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":n3_4" to="n3_c3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":n3_5" to="n3_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_0" to="s1_w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1_1" to="s1_s2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s1_2" to="s1_c1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1_3" to="s1_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_4" to="s1_s2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1_5" to="s1_c1" fromLane="0" toLane="0" via=":s1_6_0" dir="l" state="m"/>
    <connection from=":s1_6" to="s1_c1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2_0" to="s2_s1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s2_0" to="s2_s1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":s2_2" to="s2_s3" fromLane="0" toLane="0" via=":s2_8_0" dir="l" state="m"/>
    <connection from=":s2_8" to="s2_s3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2_3" to="s2_c2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s2_4" to="s2_s1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s2_5" to="s2_c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s2_6" to="s2_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_7" to="s2_c2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s3_0" to="s3_s2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3_1" to="s3_e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":s3_2" to="s3_c3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s3_3" to="s3_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3_4" to="s3_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3_5" to="s3_c3" fromLane="0" toLane="0" via=":s3_6_0" dir="l" state="m"/>
    <connection from=":s3_6" to="s3_c3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":w_0" to="w_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_1" to="w_c1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":w_2" to="w_n1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":w_3" to="w_s1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":w_4" to="w_c1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":w_5" to="w_n1" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
