<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence.Keeper.executor" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="action.Keeper.CloseTheShotAngle">
 <graphics><position x="3895.0" y="60.0"/></graphics>
 <name><value>action.Keeper.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKClose2Ball">
 <graphics><position x="778.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKClose2Ball">
 <graphics><position x="597.0" y="280.0"/></graphics>
 <name><value>predicate.Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKSeeBall">
 <graphics><position x="987.0" y="280.0"/></graphics>
 <name><value>predicate.Keeper.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="1272.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="1147.0" y="280.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.KickBall">
 <graphics><position x="3484.0" y="60.0"/></graphics>
 <name><value>action.Keeper.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="68.0" y="280.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="228.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.CatchBall">
 <graphics><position x="3686.0" y="60.0"/></graphics>
 <name><value>action.Keeper.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefHasBall">
 <graphics><position x="416.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Back.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.DefendOnGoalLine">
 <graphics><position x="4418.0" y="60.0"/></graphics>
 <name><value>action.Keeper.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInGoal">
 <graphics><position x="2414.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInCloseGoal">
 <graphics><position x="1857.0" y="280.0"/></graphics>
 <name><value>predicate.Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInGoal">
 <graphics><position x="2261.0" y="280.0"/></graphics>
 <name><value>predicate.Keeper.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInCloseGoal">
 <graphics><position x="2045.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPosition">
 <graphics><position x="2595.0" y="280.0"/></graphics>
 <name><value>predicate.Keeper.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPenaltyArea">
 <graphics><position x="1425.0" y="280.0"/></graphics>
 <name><value>predicate.Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPenaltyArea">
 <graphics><position x="1627.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInOffGoal">
 <graphics><position x="2985.0" y="280.0"/></graphics>
 <name><value>predicate.Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInOffGoal">
 <graphics><position x="3159.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.Go2HomePosition">
 <graphics><position x="4676.0" y="60.0"/></graphics>
 <name><value>action.Keeper.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPosition">
 <graphics><position x="2776.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.GoTowardsTheBall">
 <graphics><position x="4160.0" y="60.0"/></graphics>
 <name><value>action.Keeper.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.StopGK">
 <graphics><position x="531.0" y="398.0"/></graphics>
 <name><value>action.Keeper.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKStopped">
 <graphics><position x="263.0" y="618.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStopped">
 <graphics><position x="103.0" y="618.0"/></graphics>
 <name><value>predicate.Keeper.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="Keeper.CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="549.0" y="170.0"/></graphics>
 <name><value>Keeper.CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.CloseTheShotAngle.BallStopped">
 <graphics><position x="1156.0" y="170.0"/></graphics>
 <name><value>Keeper.CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.KickBall.NOT_GKHasBall">
 <graphics><position x="68.0" y="170.0"/></graphics>
 <name><value>Keeper.KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.CatchBall.GKHasBall">
 <graphics><position x="319.0" y="170.0"/></graphics>
 <name><value>Keeper.CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal">
 <graphics><position x="2217.0" y="170.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea">
 <graphics><position x="1749.0" y="170.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal">
 <graphics><position x="2671.0" y="170.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.BallStopped">
 <graphics><position x="1456.0" y="170.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.Go2HomePosition.GKInPosition">
 <graphics><position x="3111.0" y="170.0"/></graphics>
 <name><value>Keeper.Go2HomePosition.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="856.0" y="170.0"/></graphics>
 <name><value>Keeper.GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.StopGK.GKStopped">
 <graphics><position x="68.0" y="508.0"/></graphics>
 <name><value>Keeper.StopGK.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="action.Keeper.CloseTheShotAngle to Keeper.CloseTheShotAngle.GKClose2Ball" source="action.Keeper.CloseTheShotAngle" target="Keeper.CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3910.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3907.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="564.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="564.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.CloseTheShotAngle.GKClose2Ball" source="Keeper.GKSeeBall" target="Keeper.CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1002.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="996.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="570.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="564.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.CloseTheShotAngle.GKClose2Ball" source="NOT_Keeper.GKClose2Ball" target="Keeper.CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="793.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="790.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="564.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="564.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.GKClose2Ball to action.Keeper.CloseTheShotAngle" source="Keeper.CloseTheShotAngle.GKClose2Ball" target="action.Keeper.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="564.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="564.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3907.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3910.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.GKClose2Ball to Keeper.GKSeeBall" source="Keeper.CloseTheShotAngle.GKClose2Ball" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="564.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="570.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="996.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1002.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.GKClose2Ball to Keeper.GKClose2Ball" source="Keeper.CloseTheShotAngle.GKClose2Ball" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="564.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="558.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="612.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="612.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CloseTheShotAngle to Keeper.CloseTheShotAngle.BallStopped" source="action.Keeper.CloseTheShotAngle" target="Keeper.CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3910.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3913.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1171.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1171.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.CloseTheShotAngle.BallStopped" source="Keeper.GKSeeBall" target="Keeper.CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1002.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1002.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1165.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1171.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to Keeper.CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="Keeper.CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1287.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1284.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1177.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1171.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.BallStopped to action.Keeper.CloseTheShotAngle" source="Keeper.CloseTheShotAngle.BallStopped" target="action.Keeper.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1171.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1171.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3913.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3910.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.BallStopped to Keeper.GKSeeBall" source="Keeper.CloseTheShotAngle.BallStopped" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1171.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1165.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1002.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1002.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CloseTheShotAngle.BallStopped to BallStopped" source="Keeper.CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1171.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1171.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1159.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1162.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.KickBall to Keeper.KickBall.NOT_GKHasBall" source="action.Keeper.KickBall" target="Keeper.KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3499.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3499.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.KickBall.NOT_GKHasBall" source="Keeper.GKSeeBall" target="Keeper.KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1002.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="990.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="89.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.KickBall.NOT_GKHasBall" source="Keeper.GKHasBall" target="Keeper.KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="80.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="77.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.KickBall.NOT_GKHasBall to action.Keeper.KickBall" source="Keeper.KickBall.NOT_GKHasBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3499.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3499.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.KickBall.NOT_GKHasBall to Keeper.GKSeeBall" source="Keeper.KickBall.NOT_GKHasBall" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="89.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="990.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1002.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.KickBall.NOT_GKHasBall to NOT_Keeper.GKHasBall" source="Keeper.KickBall.NOT_GKHasBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="240.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="243.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.CatchBall.GKHasBall" source="action.Keeper.CatchBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3701.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3701.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="334.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="334.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.CatchBall.GKHasBall" source="Keeper.GKSeeBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1002.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="993.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="346.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="334.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.CatchBall.GKHasBall" source="Keeper.GKClose2Ball" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="612.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="606.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="340.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="334.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Keeper.CatchBall.GKHasBall" source="NOT_Back.DefHasBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="431.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="431.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="334.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="334.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.CatchBall.GKHasBall" source="NOT_Keeper.GKHasBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="243.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="246.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="328.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="334.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CatchBall.GKHasBall to action.Keeper.CatchBall" source="Keeper.CatchBall.GKHasBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="334.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="334.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3701.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3701.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CatchBall.GKHasBall to Keeper.GKSeeBall" source="Keeper.CatchBall.GKHasBall" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="334.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="346.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="993.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1002.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CatchBall.GKHasBall to Keeper.GKClose2Ball" source="Keeper.CatchBall.GKHasBall" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="334.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="340.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="606.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="612.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CatchBall.GKHasBall to NOT_Back.DefHasBall" source="Keeper.CatchBall.GKHasBall" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="334.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="334.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="431.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="431.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.CatchBall.GKHasBall to Keeper.GKHasBall" source="Keeper.CatchBall.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="334.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="322.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="86.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4433.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4436.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2232.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2232.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1002.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1011.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2220.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2232.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2610.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2610.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2244.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2232.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="NOT_Keeper.GKInGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2429.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2429.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2239.2" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2232.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInCloseGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="Keeper.GKInCloseGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1872.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1872.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2224.8" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2232.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2232.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2232.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4436.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4433.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2232.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2220.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1011.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1002.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2232.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2244.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2610.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2610.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to Keeper.GKInGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2232.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2234.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2276.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2276.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to NOT_Keeper.GKInCloseGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="NOT_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2232.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2229.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2060.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2060.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4433.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4430.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1764.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1764.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1002.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1008.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1752.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1764.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2610.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2604.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1776.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1764.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="NOT_Keeper.GKInGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2429.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2423.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1771.2" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1764.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPenaltyArea to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKInPenaltyArea" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1440.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1440.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1756.8" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1764.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1764.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1764.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4430.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4433.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1764.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1752.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1008.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1002.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1764.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1776.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2604.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2610.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to Keeper.GKInGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1764.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1766.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2270.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2276.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to NOT_Keeper.GKInPenaltyArea" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="NOT_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1764.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1761.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1642.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1642.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4433.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4442.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2686.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2686.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1002.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1014.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2674.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2686.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2610.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2616.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2688.4" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2686.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2429.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2435.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2683.6" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2686.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInOffGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3000.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3000.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2693.2" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2686.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2686.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2686.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4442.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4433.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2686.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2674.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1014.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1002.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2686.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2688.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2616.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2610.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to Keeper.GKInGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2686.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2678.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2282.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2276.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2686.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2698.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3174.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3174.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.BallStopped" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4433.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4424.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1471.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1471.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.BallStopped" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1002.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1005.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1462.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1471.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.BallStopped" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2610.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2598.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1480.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1471.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to Keeper.DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1287.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1290.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1474.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1471.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.BallStopped" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1471.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1471.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4424.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4433.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.BallStopped" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1471.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1462.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1005.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1002.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.BallStopped" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1471.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1480.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2598.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2610.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to BallStopped" source="Keeper.DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1471.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1468.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1165.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1162.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.Go2HomePosition.GKInPosition" source="action.Keeper.Go2HomePosition" target="Keeper.Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4691.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4691.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="3126.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="3126.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKInPosition to Keeper.Go2HomePosition.GKInPosition" source="NOT_Keeper.GKInPosition" target="Keeper.Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2791.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2791.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="3129.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="3126.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.Go2HomePosition.GKInPosition to action.Keeper.Go2HomePosition" source="Keeper.Go2HomePosition.GKInPosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3126.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3126.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4691.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4691.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.Go2HomePosition.GKInPosition to Keeper.GKInPosition" source="Keeper.Go2HomePosition.GKInPosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3126.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="3123.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2622.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2610.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.GoTowardsTheBall to Keeper.GoTowardsTheBall.GKClose2Ball" source="action.Keeper.GoTowardsTheBall" target="Keeper.GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4175.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4175.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="871.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="871.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.GoTowardsTheBall.GKClose2Ball" source="Keeper.GKSeeBall" target="Keeper.GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1002.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="999.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="877.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="871.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.GoTowardsTheBall.GKClose2Ball" source="NOT_Keeper.GKClose2Ball" target="Keeper.GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="793.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="796.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="871.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="871.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GoTowardsTheBall.GKClose2Ball to action.Keeper.GoTowardsTheBall" source="Keeper.GoTowardsTheBall.GKClose2Ball" target="action.Keeper.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="871.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="871.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4175.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4175.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GoTowardsTheBall.GKClose2Ball to Keeper.GKSeeBall" source="Keeper.GoTowardsTheBall.GKClose2Ball" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="871.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="877.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="999.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1002.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GoTowardsTheBall.GKClose2Ball to Keeper.GKClose2Ball" source="Keeper.GoTowardsTheBall.GKClose2Ball" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="871.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="865.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="618.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="612.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.StopGK to Keeper.StopGK.GKStopped" source="action.Keeper.StopGK" target="Keeper.StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="546.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="546.0" y="444.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="500.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKStopped to Keeper.StopGK.GKStopped" source="NOT_Keeper.GKStopped" target="Keeper.StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="278.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="278.0" y="610.0" curvePoint="false"/>
 <arcpath id="002" x="86.0" y="554.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="Keeper.StopGK.GKStopped to action.Keeper.StopGK" source="Keeper.StopGK.GKStopped" target="action.Keeper.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="500.0" curvePoint="false"/>
 <arcpath id="002" x="546.0" y="444.0" curvePoint="false"/>
 <arcpath id="003" x="546.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="Keeper.StopGK.GKStopped to Keeper.GKStopped" source="Keeper.StopGK.GKStopped" target="Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="80.0" y="554.0" curvePoint="false"/>
 <arcpath id="002" x="118.0" y="610.0" curvePoint="false"/>
 <arcpath id="003" x="118.0" y="633.0" curvePoint="false"/>
</arc>
</net>
</pnml>
