<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Goalkeeper.executor" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="action.CloseTheShotAngle">
 <graphics><position x="3160.0" y="60.0"/></graphics>
 <name><value>action.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKClose2Ball">
 <graphics><position x="490.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKClose2Ball">
 <graphics><position x="358.0" y="280.0"/></graphics>
 <name><value>predicate.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKSeeBall">
 <graphics><position x="650.0" y="280.0"/></graphics>
 <name><value>predicate.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="886.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="761.0" y="280.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.KickBall">
 <graphics><position x="2847.0" y="60.0"/></graphics>
 <name><value>action.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKHasBall">
 <graphics><position x="108.0" y="280.0"/></graphics>
 <name><value>predicate.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKHasBall">
 <graphics><position x="219.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.CatchBall">
 <graphics><position x="3000.0" y="60.0"/></graphics>
 <name><value>action.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.DefendOnGoalLine">
 <graphics><position x="3585.0" y="60.0"/></graphics>
 <name><value>action.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInGoal">
 <graphics><position x="1783.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInCloseGoal">
 <graphics><position x="1373.0" y="280.0"/></graphics>
 <name><value>predicate.GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInGoal">
 <graphics><position x="1679.0" y="280.0"/></graphics>
 <name><value>predicate.GKInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInCloseGoal">
 <graphics><position x="1512.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPosition">
 <graphics><position x="1915.0" y="280.0"/></graphics>
 <name><value>predicate.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInPenaltyArea">
 <graphics><position x="1039.0" y="280.0"/></graphics>
 <name><value>predicate.GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPenaltyArea">
 <graphics><position x="1192.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKInOffGoal">
 <graphics><position x="2207.0" y="280.0"/></graphics>
 <name><value>predicate.GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInOffGoal">
 <graphics><position x="2332.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Go2HomePosition">
 <graphics><position x="3794.0" y="60.0"/></graphics>
 <name><value>action.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKInPosition">
 <graphics><position x="2047.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.GoTowardsTheBall">
 <graphics><position x="3376.0" y="60.0"/></graphics>
 <name><value>action.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.StopGK">
 <graphics><position x="433.0" y="398.0"/></graphics>
 <name><value>action.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_GKStopped">
 <graphics><position x="214.0" y="618.0"/></graphics>
 <name><value>predicate.NOT_GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="GKStopped">
 <graphics><position x="103.0" y="618.0"/></graphics>
 <name><value>predicate.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="451.0" y="170.0"/></graphics>
 <name><value>CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CloseTheShotAngle.BallStopped">
 <graphics><position x="960.0" y="170.0"/></graphics>
 <name><value>CloseTheShotAngle.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="KickBall.NOT_GKHasBall">
 <graphics><position x="68.0" y="170.0"/></graphics>
 <name><value>KickBall.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CatchBall.GKHasBall">
 <graphics><position x="270.0" y="170.0"/></graphics>
 <name><value>CatchBall.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal">
 <graphics><position x="1825.0" y="170.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea">
 <graphics><position x="1455.0" y="170.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal">
 <graphics><position x="2181.0" y="170.0"/></graphics>
 <name><value>DefendOnGoalLine.GKInGoal.from_GKInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="DefendOnGoalLine.BallStopped">
 <graphics><position x="1211.0" y="170.0"/></graphics>
 <name><value>DefendOnGoalLine.BallStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Go2HomePosition.GKInPosition">
 <graphics><position x="2523.0" y="170.0"/></graphics>
 <name><value>Go2HomePosition.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="709.0" y="170.0"/></graphics>
 <name><value>GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="StopGK.GKStopped">
 <graphics><position x="68.0" y="508.0"/></graphics>
 <name><value>StopGK.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.GKClose2Ball" source="action.CloseTheShotAngle" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3175.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3172.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="466.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="466.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.GKClose2Ball" source="GKSeeBall" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="665.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="659.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="472.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="466.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to CloseTheShotAngle.GKClose2Ball" source="NOT_GKClose2Ball" target="CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="505.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="502.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="466.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="466.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to action.CloseTheShotAngle" source="CloseTheShotAngle.GKClose2Ball" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="466.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="466.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3172.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3175.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKSeeBall" source="CloseTheShotAngle.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="466.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="472.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="659.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="665.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.GKClose2Ball to GKClose2Ball" source="CloseTheShotAngle.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="466.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="460.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="373.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="373.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.CloseTheShotAngle to CloseTheShotAngle.BallStopped" source="action.CloseTheShotAngle" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3175.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3178.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="975.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="975.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CloseTheShotAngle.BallStopped" source="GKSeeBall" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="665.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="665.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="969.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="975.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="901.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="898.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="981.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="975.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to action.CloseTheShotAngle" source="CloseTheShotAngle.BallStopped" target="action.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="975.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="975.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3178.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3175.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to GKSeeBall" source="CloseTheShotAngle.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="975.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="969.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="665.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="665.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CloseTheShotAngle.BallStopped to BallStopped" source="CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="975.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="975.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="773.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="776.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.KickBall to KickBall.NOT_GKHasBall" source="action.KickBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2862.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2862.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to KickBall.NOT_GKHasBall" source="GKSeeBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="665.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="653.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="89.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKHasBall to KickBall.NOT_GKHasBall" source="GKHasBall" target="KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="120.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="77.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to action.KickBall" source="KickBall.NOT_GKHasBall" target="action.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="2862.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="2862.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to GKSeeBall" source="KickBall.NOT_GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="89.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="653.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="665.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="KickBall.NOT_GKHasBall to NOT_GKHasBall" source="KickBall.NOT_GKHasBall" target="NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="231.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="234.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.CatchBall to CatchBall.GKHasBall" source="action.CatchBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3015.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3015.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="285.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="285.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to CatchBall.GKHasBall" source="GKSeeBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="665.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="656.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="294.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="285.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKClose2Ball to CatchBall.GKHasBall" source="GKClose2Ball" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="373.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="367.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="288.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="285.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKHasBall to CatchBall.GKHasBall" source="NOT_GKHasBall" target="CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="234.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="237.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="282.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="285.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to action.CatchBall" source="CatchBall.GKHasBall" target="action.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="285.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="285.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3015.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3015.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKSeeBall" source="CatchBall.GKHasBall" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="285.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="294.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="656.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="665.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKClose2Ball" source="CatchBall.GKHasBall" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="285.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="288.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="367.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="373.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="CatchBall.GKHasBall to GKHasBall" source="CatchBall.GKHasBall" target="GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="285.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="276.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="126.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3600.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3603.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1840.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1840.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="665.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="674.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1828.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1840.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1930.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1930.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1852.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1840.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1798.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1798.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1847.2" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1840.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInCloseGoal to DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" source="GKInCloseGoal" target="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1388.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1388.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1832.8" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1840.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1840.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1840.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3603.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3600.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1840.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1828.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="674.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="665.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1840.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1852.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1930.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1930.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1840.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1842.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1694.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1694.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal to NOT_GKInCloseGoal" source="DefendOnGoalLine.GKInGoal.from_GKInCloseGoal" target="NOT_GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1840.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1837.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1527.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1527.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3600.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3597.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1470.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1470.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="665.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="671.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1458.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1470.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1930.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1924.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1482.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1470.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1798.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1792.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1477.2" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1470.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInPenaltyArea to DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" source="GKInPenaltyArea" target="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1054.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1054.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1462.8" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1470.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1470.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1470.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3597.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3600.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1470.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1458.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="671.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="665.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1470.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1482.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1924.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1930.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1470.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1472.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1688.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1694.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea to NOT_GKInPenaltyArea" source="DefendOnGoalLine.GKInGoal.from_GKInPenaltyArea" target="NOT_GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1470.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1467.6" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1207.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1207.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="action.DefendOnGoalLine" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3600.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3609.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2196.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2196.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKSeeBall" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="665.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="677.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2184.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2196.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInPosition" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1930.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1936.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2198.4" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2196.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="NOT_GKInGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1798.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1804.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2193.6" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2196.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInOffGoal to DefendOnGoalLine.GKInGoal.from_GKInOffGoal" source="GKInOffGoal" target="DefendOnGoalLine.GKInGoal.from_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2222.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2222.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2203.2" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2196.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to action.DefendOnGoalLine" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2196.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2196.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3609.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3600.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKSeeBall" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2196.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2184.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="677.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="665.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInPosition" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2196.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2198.4" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1936.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1930.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to GKInGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2196.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2188.8" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1700.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1694.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.GKInGoal.from_GKInOffGoal to NOT_GKInOffGoal" source="DefendOnGoalLine.GKInGoal.from_GKInOffGoal" target="NOT_GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2196.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2208.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2347.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2347.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.DefendOnGoalLine to DefendOnGoalLine.BallStopped" source="action.DefendOnGoalLine" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3600.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3591.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1226.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1226.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to DefendOnGoalLine.BallStopped" source="GKSeeBall" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="665.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="668.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1217.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1226.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKInPosition to DefendOnGoalLine.BallStopped" source="GKInPosition" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1930.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1918.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1235.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1226.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallStopped to DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="901.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="904.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1229.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1226.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to action.DefendOnGoalLine" source="DefendOnGoalLine.BallStopped" target="action.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1226.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1226.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3591.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3600.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKSeeBall" source="DefendOnGoalLine.BallStopped" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1226.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1217.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="668.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="665.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to GKInPosition" source="DefendOnGoalLine.BallStopped" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1226.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1235.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1918.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1930.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="DefendOnGoalLine.BallStopped to BallStopped" source="DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1226.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1223.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="779.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="776.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Go2HomePosition to Go2HomePosition.GKInPosition" source="action.Go2HomePosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3809.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3809.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2538.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2538.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKInPosition to Go2HomePosition.GKInPosition" source="NOT_GKInPosition" target="Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2062.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2062.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2541.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2538.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to action.Go2HomePosition" source="Go2HomePosition.GKInPosition" target="action.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2538.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2538.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3809.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3809.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Go2HomePosition.GKInPosition to GKInPosition" source="Go2HomePosition.GKInPosition" target="GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2538.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2535.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1942.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1930.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.GoTowardsTheBall to GoTowardsTheBall.GKClose2Ball" source="action.GoTowardsTheBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3391.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3391.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="724.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="724.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GKSeeBall to GoTowardsTheBall.GKClose2Ball" source="GKSeeBall" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="665.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="662.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="730.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="724.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKClose2Ball to GoTowardsTheBall.GKClose2Ball" source="NOT_GKClose2Ball" target="GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="505.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="508.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="724.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="724.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to action.GoTowardsTheBall" source="GoTowardsTheBall.GKClose2Ball" target="action.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="724.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="724.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3391.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3391.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKSeeBall" source="GoTowardsTheBall.GKClose2Ball" target="GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="724.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="730.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="662.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="665.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="GoTowardsTheBall.GKClose2Ball to GKClose2Ball" source="GoTowardsTheBall.GKClose2Ball" target="GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="724.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="718.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="379.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="373.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.StopGK to StopGK.GKStopped" source="action.StopGK" target="StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="448.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="448.0" y="444.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="500.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="NOT_GKStopped to StopGK.GKStopped" source="NOT_GKStopped" target="StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="229.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="229.0" y="610.0" curvePoint="false"/>
 <arcpath id="002" x="86.0" y="554.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="StopGK.GKStopped to action.StopGK" source="StopGK.GKStopped" target="action.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="500.0" curvePoint="false"/>
 <arcpath id="002" x="448.0" y="444.0" curvePoint="false"/>
 <arcpath id="003" x="448.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="StopGK.GKStopped to GKStopped" source="StopGK.GKStopped" target="GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="80.0" y="554.0" curvePoint="false"/>
 <arcpath id="002" x="118.0" y="610.0" curvePoint="false"/>
 <arcpath id="003" x="118.0" y="633.0" curvePoint="false"/>
</arc>
</net>
</pnml>
