<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.executor" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="action.CloseTheShotAngle">
 <graphics><position x="1079.0" y="60.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="478.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="346.0" y="280.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="638.0" y="280.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="193.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="68.0" y="280.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="1455.0" y="60.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="749.0" y="280.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="860.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="1295.0" y="60.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="68.0" y="170.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="326.0" y="170.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="758.0" y="170.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="577.0" y="170.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1094.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1091.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="653.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="644.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="89.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="493.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="493.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1091.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1094.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="89.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="644.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="653.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="77.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="358.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="361.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1094.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1097.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="341.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="341.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="653.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="650.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="347.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="341.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="208.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="208.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="341.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="341.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="341.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="341.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1097.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1094.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="341.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="347.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="650.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="653.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="341.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="335.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1470.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1470.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="773.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="773.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="653.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="662.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="767.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="773.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="764.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="767.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="773.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="773.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="773.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="773.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1470.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1470.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="773.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="767.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="662.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="653.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="773.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="779.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="878.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="875.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1310.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1310.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="592.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="592.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="653.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="656.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="589.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="592.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="361.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="364.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="583.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="592.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="875.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="872.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="601.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="592.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="592.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="592.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="1310.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="1310.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="592.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="589.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="656.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="653.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="592.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="583.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="364.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="361.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="592.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="595.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="761.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="764.0" y="295.0" curvePoint="false"/>
</arc>
</net>
</pnml>
